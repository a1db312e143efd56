// The DICOM tags Sightline reads or writes, each named once: (group, element) and the
// keyword of the DICOM standard's data dictionary (PS3.6), so code says what it means and
// never repeats raw hex. io builds gdcm::Tag values from these (io/dicom_values.h); core stays
// free of GDCM. Private Siemens elements carry descriptive names (they have no keyword) and
// sit at the element numbers the phantom writes; io finds them through their private creator.
#pragma once
#include <cstdint>

namespace core {

struct DicomTag {
  uint16_t group;
  uint16_t element;
  const char* keyword;
};

namespace tag {
inline constexpr DicomTag TransferSyntaxUID{0x0002, 0x0010, "TransferSyntaxUID"};
inline constexpr DicomTag ImageType{0x0008, 0x0008, "ImageType"};
inline constexpr DicomTag SOPClassUID{0x0008, 0x0016, "SOPClassUID"};
inline constexpr DicomTag SOPInstanceUID{0x0008, 0x0018, "SOPInstanceUID"};
inline constexpr DicomTag StudyDate{0x0008, 0x0020, "StudyDate"};
inline constexpr DicomTag SeriesDate{0x0008, 0x0021, "SeriesDate"};
inline constexpr DicomTag ContentDate{0x0008, 0x0023, "ContentDate"};
inline constexpr DicomTag StudyTime{0x0008, 0x0030, "StudyTime"};
inline constexpr DicomTag SeriesTime{0x0008, 0x0031, "SeriesTime"};
inline constexpr DicomTag ContentTime{0x0008, 0x0033, "ContentTime"};
inline constexpr DicomTag AccessionNumber{0x0008, 0x0050, "AccessionNumber"};
inline constexpr DicomTag Modality{0x0008, 0x0060, "Modality"};
inline constexpr DicomTag Manufacturer{0x0008, 0x0070, "Manufacturer"};
inline constexpr DicomTag InstitutionName{0x0008, 0x0080, "InstitutionName"};
inline constexpr DicomTag ReferringPhysicianName{0x0008, 0x0090, "ReferringPhysicianName"};
inline constexpr DicomTag StudyDescription{0x0008, 0x1030, "StudyDescription"};
inline constexpr DicomTag SeriesDescription{0x0008, 0x103E, "SeriesDescription"};
inline constexpr DicomTag FrameType{0x0008, 0x9007, "FrameType"};
inline constexpr DicomTag ComplexImageComponent{0x0008, 0x9208, "ComplexImageComponent"};
inline constexpr DicomTag PatientName{0x0010, 0x0010, "PatientName"};
inline constexpr DicomTag PatientID{0x0010, 0x0020, "PatientID"};
inline constexpr DicomTag PatientBirthDate{0x0010, 0x0030, "PatientBirthDate"};
inline constexpr DicomTag PatientSex{0x0010, 0x0040, "PatientSex"};
inline constexpr DicomTag PatientAge{0x0010, 0x1010, "PatientAge"};
inline constexpr DicomTag ScanningSequence{0x0018, 0x0020, "ScanningSequence"};
inline constexpr DicomTag SequenceVariant{0x0018, 0x0021, "SequenceVariant"};
inline constexpr DicomTag ScanOptions{0x0018, 0x0022, "ScanOptions"};
inline constexpr DicomTag MRAcquisitionType{0x0018, 0x0023, "MRAcquisitionType"};
inline constexpr DicomTag SliceThickness{0x0018, 0x0050, "SliceThickness"};
inline constexpr DicomTag KVP{0x0018, 0x0060, "KVP"};
inline constexpr DicomTag RepetitionTime{0x0018, 0x0080, "RepetitionTime"};
inline constexpr DicomTag EchoTime{0x0018, 0x0081, "EchoTime"};
inline constexpr DicomTag EchoNumbers{0x0018, 0x0086, "EchoNumbers"};
inline constexpr DicomTag MagneticFieldStrength{0x0018, 0x0087, "MagneticFieldStrength"};
inline constexpr DicomTag SpacingBetweenSlices{0x0018, 0x0088, "SpacingBetweenSlices"};
inline constexpr DicomTag EchoTrainLength{0x0018, 0x0091, "EchoTrainLength"};
inline constexpr DicomTag GantryDetectorTilt{0x0018, 0x1120, "GantryDetectorTilt"};
inline constexpr DicomTag ImagerPixelSpacing{0x0018, 0x1164, "ImagerPixelSpacing"};
inline constexpr DicomTag PatientPosition{0x0018, 0x5100, "PatientPosition"};
inline constexpr DicomTag EffectiveEchoTime{0x0018, 0x9082, "EffectiveEchoTime"};
inline constexpr DicomTag MREchoSequence{0x0018, 0x9114, "MREchoSequence"};
inline constexpr DicomTag MRImageFrameTypeSequence{0x0018, 0x9226, "MRImageFrameTypeSequence"};
inline constexpr DicomTag CTImageFrameTypeSequence{0x0018, 0x9329, "CTImageFrameTypeSequence"};
inline constexpr DicomTag SiemensMrHeaderCreator{0x0019, 0x0010, "SiemensMrHeaderCreator"};
inline constexpr DicomTag SiemensNumberOfImagesInMosaic{0x0019, 0x100A, "SiemensNumberOfImagesInMosaic"};
inline constexpr DicomTag StudyInstanceUID{0x0020, 0x000D, "StudyInstanceUID"};
inline constexpr DicomTag SeriesInstanceUID{0x0020, 0x000E, "SeriesInstanceUID"};
inline constexpr DicomTag StudyID{0x0020, 0x0010, "StudyID"};
inline constexpr DicomTag SeriesNumber{0x0020, 0x0011, "SeriesNumber"};
inline constexpr DicomTag AcquisitionNumber{0x0020, 0x0012, "AcquisitionNumber"};
inline constexpr DicomTag InstanceNumber{0x0020, 0x0013, "InstanceNumber"};
inline constexpr DicomTag ImagePositionPatient{0x0020, 0x0032, "ImagePositionPatient"};
inline constexpr DicomTag ImageOrientationPatient{0x0020, 0x0037, "ImageOrientationPatient"};
inline constexpr DicomTag FrameOfReferenceUID{0x0020, 0x0052, "FrameOfReferenceUID"};
inline constexpr DicomTag TemporalPositionIdentifier{0x0020, 0x0100, "TemporalPositionIdentifier"};
inline constexpr DicomTag PositionReferenceIndicator{0x0020, 0x1040, "PositionReferenceIndicator"};
inline constexpr DicomTag SliceLocation{0x0020, 0x1041, "SliceLocation"};
inline constexpr DicomTag StackID{0x0020, 0x9056, "StackID"};
inline constexpr DicomTag InStackPositionNumber{0x0020, 0x9057, "InStackPositionNumber"};
inline constexpr DicomTag FrameContentSequence{0x0020, 0x9111, "FrameContentSequence"};
inline constexpr DicomTag PlanePositionSequence{0x0020, 0x9113, "PlanePositionSequence"};
inline constexpr DicomTag PlaneOrientationSequence{0x0020, 0x9116, "PlaneOrientationSequence"};
inline constexpr DicomTag TemporalPositionIndex{0x0020, 0x9128, "TemporalPositionIndex"};
inline constexpr DicomTag DimensionIndexValues{0x0020, 0x9157, "DimensionIndexValues"};
inline constexpr DicomTag DimensionOrganizationUID{0x0020, 0x9164, "DimensionOrganizationUID"};
inline constexpr DicomTag DimensionIndexPointer{0x0020, 0x9165, "DimensionIndexPointer"};
inline constexpr DicomTag FunctionalGroupPointer{0x0020, 0x9167, "FunctionalGroupPointer"};
inline constexpr DicomTag DimensionOrganizationSequence{0x0020, 0x9221, "DimensionOrganizationSequence"};
inline constexpr DicomTag DimensionIndexSequence{0x0020, 0x9222, "DimensionIndexSequence"};
inline constexpr DicomTag SamplesPerPixel{0x0028, 0x0002, "SamplesPerPixel"};
inline constexpr DicomTag PhotometricInterpretation{0x0028, 0x0004, "PhotometricInterpretation"};
inline constexpr DicomTag NumberOfFrames{0x0028, 0x0008, "NumberOfFrames"};
inline constexpr DicomTag Rows{0x0028, 0x0010, "Rows"};
inline constexpr DicomTag Columns{0x0028, 0x0011, "Columns"};
inline constexpr DicomTag PixelSpacing{0x0028, 0x0030, "PixelSpacing"};
inline constexpr DicomTag BitsAllocated{0x0028, 0x0100, "BitsAllocated"};
inline constexpr DicomTag BitsStored{0x0028, 0x0101, "BitsStored"};
inline constexpr DicomTag HighBit{0x0028, 0x0102, "HighBit"};
inline constexpr DicomTag PixelRepresentation{0x0028, 0x0103, "PixelRepresentation"};
inline constexpr DicomTag WindowCenter{0x0028, 0x1050, "WindowCenter"};
inline constexpr DicomTag WindowWidth{0x0028, 0x1051, "WindowWidth"};
inline constexpr DicomTag RescaleIntercept{0x0028, 0x1052, "RescaleIntercept"};
inline constexpr DicomTag RescaleSlope{0x0028, 0x1053, "RescaleSlope"};
inline constexpr DicomTag RescaleType{0x0028, 0x1054, "RescaleType"};
inline constexpr DicomTag PixelMeasuresSequence{0x0028, 0x9110, "PixelMeasuresSequence"};
inline constexpr DicomTag PixelValueTransformationSequence{0x0028, 0x9145, "PixelValueTransformationSequence"};
inline constexpr DicomTag SiemensCsaHeaderCreator{0x0029, 0x0010, "SiemensCsaHeaderCreator"};
inline constexpr DicomTag SiemensCsaImageHeaderInfo{0x0029, 0x1010, "SiemensCsaImageHeaderInfo"};
inline constexpr DicomTag GridFrameOffsetVector{0x3004, 0x000C, "GridFrameOffsetVector"};
inline constexpr DicomTag SharedFunctionalGroupsSequence{0x5200, 0x9229, "SharedFunctionalGroupsSequence"};
inline constexpr DicomTag PerFrameFunctionalGroupsSequence{0x5200, 0x9230, "PerFrameFunctionalGroupsSequence"};
inline constexpr DicomTag PixelData{0x7FE0, 0x0010, "PixelData"};
}  // namespace tag

// Every tag above, for look-ups by number (and the table's own tests).
inline constexpr DicomTag kDicomTags[] = {
    tag::TransferSyntaxUID, tag::ImageType, tag::SOPClassUID, tag::SOPInstanceUID, tag::StudyDate,
    tag::SeriesDate, tag::ContentDate, tag::StudyTime, tag::SeriesTime, tag::ContentTime,
    tag::AccessionNumber, tag::Modality, tag::Manufacturer, tag::InstitutionName, tag::ReferringPhysicianName, tag::StudyDescription, tag::SeriesDescription,
    tag::FrameType, tag::ComplexImageComponent, tag::PatientName, tag::PatientID,
    tag::PatientBirthDate, tag::PatientSex, tag::PatientAge, tag::ScanningSequence, tag::SequenceVariant,
    tag::ScanOptions, tag::MRAcquisitionType, tag::SliceThickness, tag::KVP, tag::RepetitionTime,
    tag::EchoTime, tag::EchoNumbers, tag::MagneticFieldStrength, tag::SpacingBetweenSlices,
    tag::EchoTrainLength, tag::GantryDetectorTilt, tag::ImagerPixelSpacing, tag::PatientPosition,
    tag::EffectiveEchoTime, tag::MREchoSequence, tag::MRImageFrameTypeSequence,
    tag::CTImageFrameTypeSequence, tag::SiemensMrHeaderCreator, tag::SiemensNumberOfImagesInMosaic,
    tag::StudyInstanceUID, tag::SeriesInstanceUID, tag::StudyID, tag::SeriesNumber,
    tag::AcquisitionNumber, tag::InstanceNumber, tag::ImagePositionPatient,
    tag::ImageOrientationPatient, tag::FrameOfReferenceUID, tag::TemporalPositionIdentifier,
    tag::PositionReferenceIndicator, tag::SliceLocation, tag::StackID, tag::InStackPositionNumber,
    tag::FrameContentSequence, tag::PlanePositionSequence, tag::PlaneOrientationSequence,
    tag::TemporalPositionIndex, tag::DimensionIndexValues, tag::DimensionOrganizationUID,
    tag::DimensionIndexPointer, tag::FunctionalGroupPointer, tag::DimensionOrganizationSequence,
    tag::DimensionIndexSequence, tag::SamplesPerPixel, tag::PhotometricInterpretation,
    tag::NumberOfFrames, tag::Rows, tag::Columns, tag::PixelSpacing, tag::BitsAllocated,
    tag::BitsStored, tag::HighBit, tag::PixelRepresentation, tag::WindowCenter, tag::WindowWidth,
    tag::RescaleIntercept, tag::RescaleSlope, tag::RescaleType, tag::PixelMeasuresSequence,
    tag::PixelValueTransformationSequence, tag::SiemensCsaHeaderCreator,
    tag::SiemensCsaImageHeaderInfo, tag::GridFrameOffsetVector, tag::SharedFunctionalGroupsSequence,
    tag::PerFrameFunctionalGroupsSequence, tag::PixelData,
};

}  // namespace core
