#include "phantom/dicom_writer.h"

#include <gdcmAttribute.h>
#include <gdcmDataElement.h>
#include <gdcmDataSet.h>
#include <gdcmFile.h>
#include <gdcmImage.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmTransferSyntax.h>
#include <gdcmUIDGenerator.h>
#include <gdcmWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <stdexcept>

#include "core/dicom_tags.h"
#include "phantom/decimal_string.h"

namespace phantom {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCtImageStorage = "1.2.840.10008.5.1.4.1.1.2";
constexpr const char* kMrImageStorage = "1.2.840.10008.5.1.4.1.1.4";
constexpr const char* kEnhancedCtImageStorage = "1.2.840.10008.5.1.4.1.1.2.1";
constexpr const char* kEnhancedMrImageStorage = "1.2.840.10008.5.1.4.1.1.4.1";

gdcm::TransferSyntax::TSType gdcmSyntax(TransferSyntax s) {
  switch (s) {
    case TransferSyntax::ExplicitLittleEndian: return gdcm::TransferSyntax::ExplicitVRLittleEndian;
    case TransferSyntax::ImplicitLittleEndian: return gdcm::TransferSyntax::ImplicitVRLittleEndian;
    case TransferSyntax::ExplicitBigEndian: return gdcm::TransferSyntax::ExplicitVRBigEndian;
    case TransferSyntax::RleLossless: return gdcm::TransferSyntax::RLELossless;
    case TransferSyntax::JpegLossless: return gdcm::TransferSyntax::JPEGLosslessProcess14_1;
    case TransferSyntax::JpegLsLossless: return gdcm::TransferSyntax::JPEGLSLossless;
    case TransferSyntax::Jpeg2000Lossless: return gdcm::TransferSyntax::JPEG2000Lossless;
  }
  return gdcm::TransferSyntax::ExplicitVRLittleEndian;
}

bool encapsulated(TransferSyntax s) {
  return s != TransferSyntax::ExplicitLittleEndian && s != TransferSyntax::ImplicitLittleEndian &&
         s != TransferSyntax::ExplicitBigEndian;
}

gdcm::Tag gdcmTag(const core::DicomTag& t) { return gdcm::Tag(t.group, t.element); }

// A string element, padded to even length as the standard requires.
void putString(gdcm::DataSet& ds, const core::DicomTag& tag, gdcm::VR vr, std::string value) {
  if (value.size() % 2) value += (vr == gdcm::VR::UI ? '\0' : ' ');
  gdcm::DataElement de(gdcmTag(tag));
  de.SetVR(vr);
  de.SetByteValue(value.data(), static_cast<uint32_t>(value.size()));
  ds.Replace(de);
}

template <const core::DicomTag& Tag>
void putUnsignedShort(gdcm::DataSet& ds, uint16_t value) {
  gdcm::Attribute<Tag.group, Tag.element> a;
  a.SetValue(value);
  ds.Replace(a.GetAsDataElement());
}

// Built by hand: gdcm::Attribute of a multi-valued tag (DimensionIndexValues is UL 1-n)
// has no storage until sized. Bytes are little endian; GDCM swaps them for big endian.
void putUnsignedLong(gdcm::DataSet& ds, const core::DicomTag& tag, uint32_t value) {
  const char bytes[4] = {static_cast<char>(value & 0xFF), static_cast<char>((value >> 8) & 0xFF),
                         static_cast<char>((value >> 16) & 0xFF), static_cast<char>(value >> 24)};
  gdcm::DataElement de(gdcmTag(tag));
  de.SetVR(gdcm::VR::UL);
  de.SetByteValue(bytes, 4);
  ds.Replace(de);
}

// A sequence of the given items (undefined lengths, as most writers produce).
void putSequence(gdcm::DataSet& ds, const core::DicomTag& tag, const std::vector<gdcm::DataSet>& items) {
  gdcm::SmartPointer<gdcm::SequenceOfItems> sequence = new gdcm::SequenceOfItems;
  sequence->SetLengthToUndefined();
  for (const gdcm::DataSet& nested : items) {
    gdcm::Item item;
    item.SetVLToUndefined();
    item.SetNestedDataSet(nested);
    sequence->AddItem(item);
  }
  gdcm::DataElement de(gdcmTag(tag));
  de.SetVR(gdcm::VR::SQ);
  de.SetValue(*sequence);
  de.SetVLToUndefined();
  ds.Replace(de);
}

// Deterministic Fisher-Yates shuffle of 0..n-1 (splitmix64 stream), the same on every
// standard library.
std::vector<int> permutation(int n, uint64_t seed) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  uint64_t state = seed;
  auto next = [&state] {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  for (int i = n - 1; i > 0; --i) std::swap(p[i], p[next() % static_cast<uint64_t>(i + 1)]);
  return p;
}

Vec3 encodedVector(Vec3 v) { return {encodedDecimal(v.x), encodedDecimal(v.y), encodedDecimal(v.z)}; }

std::string generateUid() {
  gdcm::UIDGenerator generator;
  return generator.Generate();
}

void validate(const Voxels& voxels, const SeriesOptions& o) {
  const core::Grid& g = voxels.grid;
  for (int i = 0; i < 3; ++i)
    if (g.dims[i] < 1) throw std::runtime_error("series dimensions must be positive");
  if (g.dims[0] > 65535 || g.dims[1] > 65535)
    throw std::runtime_error("rows and columns must fit in 16 bits");
  const size_t count = static_cast<size_t>(g.voxelCount());
  if ((voxels.type == core::VoxelType::Int16 ? voxels.int16Voxels.size() : voxels.floatVoxels.size()) !=
      count)
    throw std::runtime_error("voxel buffer does not match the grid");
  if (o.bitsStored < 8 || o.bitsStored > 16) throw std::runtime_error("bitsStored must be 8..16");
  if (!(o.rescaleSlope != 0) || !std::isfinite(o.rescaleSlope) ||
      !std::isfinite(o.rescaleIntercept))
    throw std::runtime_error("rescale slope must be non-zero and finite");
  for (int k : o.missingSlices)
    if (k < 0 || k >= g.dims[2]) throw std::runtime_error("missing slice index out of range");
  if (o.setBitsAboveHighBit && encapsulated(o.transferSyntax))
    throw std::runtime_error("bits above HighBit can only be set in uncompressed transfer syntaxes");
  if (!(g.spacingMm.x > 0) || !(g.spacingMm.y > 0) || !(g.spacingMm.z > 0))
    throw std::runtime_error("spacing must be positive");
  // ImageOrientationPatient must hold two orthogonal unit vectors; k must leave the plane.
  const Vec3 i = column(g.direction, 0), j = column(g.direction, 1), k = column(g.direction, 2);
  if (std::abs(norm(i) - 1) > 1e-6 || std::abs(norm(j) - 1) > 1e-6 || std::abs(dot(i, j)) > 1e-6)
    throw std::runtime_error("grid i and j directions must be orthonormal");
  if (std::abs(dot(normalized(k), normalized(cross(i, j)))) < 1e-3)
    throw std::runtime_error("grid k direction lies in the slice plane");
  if (o.siemensMosaic != SiemensMosaic::None) {
    if (o.modality != Modality::MR || o.enhancedMultiFrame || !o.missingSlices.empty())
      throw std::runtime_error("a Siemens mosaic is one MR file holding every slice");
    if (std::abs(std::abs(dot(normalized(k), normalized(cross(i, j)))) - 1) > 1e-9)
      throw std::runtime_error("a Siemens mosaic's slices step along their normal");
    int perRow = 1;
    while (perRow * perRow < g.dims[2]) ++perRow;
    if (int64_t{perRow} * g.dims[0] > 65535 || int64_t{perRow} * g.dims[1] > 65535)
      throw std::runtime_error("mosaic rows and columns must fit in 16 bits");
  }
}

// The data set of one slice without pixel data; identity, geometry and pixel module.
struct SliceHeader {
  const SeriesOptions& options;
  const SeriesTruth& truth;
  std::string imageOrientation, pixelSpacing, sliceThickness, slope, intercept;
  Vec3 normal;

  gdcm::DataSet build(int k, int instanceNumber, const std::string& sopUid) const {
    const bool ct = options.modality == Modality::CT;
    gdcm::DataSet ds;
    // SOP common, patient, study, series, frame of reference, equipment.
    putString(ds, core::tag::SOPClassUID, gdcm::VR::UI, truth.sopClassUid);
    putString(ds, core::tag::SOPInstanceUID, gdcm::VR::UI, sopUid);
    putString(ds, core::tag::ImageType, gdcm::VR::CS,
              ct ? "ORIGINAL\\PRIMARY\\AXIAL" : "ORIGINAL\\PRIMARY\\OTHER");
    putString(ds, core::tag::StudyDate, gdcm::VR::DA, "20261214");
    putString(ds, core::tag::StudyTime, gdcm::VR::TM, "120000");
    putString(ds, core::tag::ContentDate, gdcm::VR::DA, "20261214");
    putString(ds, core::tag::ContentTime, gdcm::VR::TM, "120000");
    putString(ds, core::tag::AccessionNumber, gdcm::VR::SH, "");
    putString(ds, core::tag::Modality, gdcm::VR::CS, ct ? "CT" : "MR");
    // Not starting with a vendor prefix ("SI", "GE", "PH"...), which converters use to pick quirks.
    putString(ds, core::tag::Manufacturer, gdcm::VR::LO, "Virtual scanner (Sightline phantom)");
    putString(ds, core::tag::ReferringPhysicianName, gdcm::VR::PN, "");
    putString(ds, core::tag::StudyDescription, gdcm::VR::LO, "Sightline phantom study");
    putString(ds, core::tag::SeriesDescription, gdcm::VR::LO, options.seriesDescription);
    putString(ds, core::tag::PatientName, gdcm::VR::PN, options.patientName);
    putString(ds, core::tag::PatientID, gdcm::VR::LO, options.patientId);
    putString(ds, core::tag::PatientBirthDate, gdcm::VR::DA, "");
    putString(ds, core::tag::PatientSex, gdcm::VR::CS, "O");
    putString(ds, core::tag::SliceThickness, gdcm::VR::DS, sliceThickness);
    putString(ds, core::tag::PatientPosition, gdcm::VR::CS, "HFS");
    if (ct) {
      putString(ds, core::tag::KVP, gdcm::VR::DS, "120");
      putString(ds, core::tag::GantryDetectorTilt, gdcm::VR::DS, formatDecimalString(options.gantryTiltDeg));
    } else {
      putString(ds, core::tag::ScanningSequence, gdcm::VR::CS, "GR");
      putString(ds, core::tag::SequenceVariant, gdcm::VR::CS, "SP");
      putString(ds, core::tag::ScanOptions, gdcm::VR::CS, "");
      putString(ds, core::tag::MRAcquisitionType, gdcm::VR::CS, "3D");
      putString(ds, core::tag::RepetitionTime, gdcm::VR::DS, "8.1");
      putString(ds, core::tag::EchoTime, gdcm::VR::DS, "3.7");
      putString(ds, core::tag::MagneticFieldStrength, gdcm::VR::DS, "3");
      putString(ds, core::tag::EchoTrainLength, gdcm::VR::IS, "1");
    }
    putString(ds, core::tag::StudyInstanceUID, gdcm::VR::UI, truth.studyUid);
    putString(ds, core::tag::SeriesInstanceUID, gdcm::VR::UI, truth.seriesUid);
    putString(ds, core::tag::StudyID, gdcm::VR::SH, "1");
    putString(ds, core::tag::SeriesNumber, gdcm::VR::IS, std::to_string(options.seriesNumber));
    putString(ds, core::tag::AcquisitionNumber, gdcm::VR::IS, "1");
    putString(ds, core::tag::InstanceNumber, gdcm::VR::IS, std::to_string(instanceNumber));
    const Vec3 position = truth.slicePositionsLps[k];
    putString(ds, core::tag::ImagePositionPatient, gdcm::VR::DS,
              joinDecimalStrings({position.x, position.y, position.z}));
    putString(ds, core::tag::ImageOrientationPatient, gdcm::VR::DS, imageOrientation);
    putString(ds, core::tag::FrameOfReferenceUID, gdcm::VR::UI, truth.frameOfReferenceUid);
    putString(ds, core::tag::PositionReferenceIndicator, gdcm::VR::LO, "");
    putString(ds, core::tag::SliceLocation, gdcm::VR::DS, formatDecimalString(dot(position, normal)));
    // Image pixel module.
    putUnsignedShort<core::tag::SamplesPerPixel>(ds, 1);
    putString(ds, core::tag::PhotometricInterpretation, gdcm::VR::CS, options.monochrome1 ? "MONOCHROME1" : "MONOCHROME2");
    putUnsignedShort<core::tag::Rows>(ds, static_cast<uint16_t>(truth.grid.dims[1]));
    putUnsignedShort<core::tag::Columns>(ds, static_cast<uint16_t>(truth.grid.dims[0]));
    putString(ds, core::tag::PixelSpacing, gdcm::VR::DS, pixelSpacing);
    putUnsignedShort<core::tag::BitsAllocated>(ds, 16);
    putUnsignedShort<core::tag::BitsStored>(ds, static_cast<uint16_t>(options.bitsStored));
    putUnsignedShort<core::tag::HighBit>(ds, static_cast<uint16_t>(options.bitsStored - 1));
    putUnsignedShort<core::tag::PixelRepresentation>(ds, options.signedPixels ? 1 : 0);
    if (ct) {
      putString(ds, core::tag::WindowCenter, gdcm::VR::DS, "40");
      putString(ds, core::tag::WindowWidth, gdcm::VR::DS, "400");
    }
    if (ct || options.rescaleSlope != 1 || options.rescaleIntercept != 0) {
      putString(ds, core::tag::RescaleIntercept, gdcm::VR::DS, intercept);
      putString(ds, core::tag::RescaleSlope, gdcm::VR::DS, slope);
      if (ct) putString(ds, core::tag::RescaleType, gdcm::VR::LO, "HU");
    }
    return ds;
  }
};

// The 16-bit word of a stored value: two's complement, high bits as the options ask.
uint16_t pixelWord(int32_t stored, const SeriesOptions& o) {
  const uint16_t word = static_cast<uint16_t>(stored);
  if (!o.setBitsAboveHighBit || o.bitsStored == 16) return word;
  const uint16_t valueBits = static_cast<uint16_t>((1u << o.bitsStored) - 1);
  return static_cast<uint16_t>((word & valueBits) | ~valueBits);
}

// The pixel data element of one slice in the requested transfer syntax.
gdcm::DataElement pixelData(const std::vector<uint16_t>& pixels, const core::Grid& grid, int frames,
                            const SeriesOptions& o) {
  gdcm::DataElement raw(gdcmTag(core::tag::PixelData));
  raw.SetVR(gdcm::VR::OW);
  raw.SetByteValue(reinterpret_cast<const char*>(pixels.data()),
                   static_cast<uint32_t>(pixels.size() * sizeof(uint16_t)));
  if (!encapsulated(o.transferSyntax)) return raw;

  // GDCM's filters keep a reference-counted pointer to their input: it must live on the heap.
  gdcm::SmartPointer<gdcm::Image> image = new gdcm::Image;
  image->SetNumberOfDimensions(frames > 1 ? 3 : 2);
  image->SetDimension(0, static_cast<unsigned>(grid.dims[0]));
  image->SetDimension(1, static_cast<unsigned>(grid.dims[1]));
  if (frames > 1) image->SetDimension(2, static_cast<unsigned>(frames));
  gdcm::PixelFormat format(o.signedPixels ? gdcm::PixelFormat::INT16 : gdcm::PixelFormat::UINT16);
  format.SetBitsStored(static_cast<unsigned short>(o.bitsStored));
  format.SetHighBit(static_cast<unsigned short>(o.bitsStored - 1));
  image->SetPixelFormat(format);
  image->SetPhotometricInterpretation(o.monochrome1 ? gdcm::PhotometricInterpretation::MONOCHROME1
                                                   : gdcm::PhotometricInterpretation::MONOCHROME2);
  image->SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  image->SetDataElement(raw);
  gdcm::ImageChangeTransferSyntax change;
  change.SetTransferSyntax(gdcmSyntax(o.transferSyntax));
  change.SetInput(*image);
  if (!change.Change())
    throw std::runtime_error(std::string("GDCM cannot encode ") + transferSyntaxUid(o.transferSyntax));
  return change.GetOutput().GetDataElement();
}

std::string fileName(const SeriesOptions& o, int number, const std::string& sopUid) {
  if (o.fileNaming == FileNaming::ByUid) return sopUid + o.fileExtension;
  char digits[16];
  std::snprintf(digits, sizeof digits, "%04d", number);
  return o.filePrefix + digits + o.fileExtension;
}


void writeFile(const std::string& path, gdcm::DataSet ds, const SeriesOptions& o) {
  gdcm::Writer writer;
  writer.SetFileName(path.c_str());
  writer.GetFile().SetDataSet(ds);
  writer.GetFile().GetHeader().SetDataSetTransferSyntax(gdcmSyntax(o.transferSyntax));
  if (!writer.Write()) throw std::runtime_error("cannot write " + path);
}

// One enhanced multi-frame file: slice geometry moves from the top level into the shared
// (orientation, spacing, rescale) and per-frame (position, stack position) functional groups.
void writeEnhanced(const SliceHeader& header, const SeriesTruth& truth, const WrittenFile& file,
                   const SeriesOptions& o) {
  const core::Grid& g = truth.grid;
  const int frames = static_cast<int>(truth.frameSliceIndices.size());
  gdcm::DataSet ds = header.build(truth.frameSliceIndices.front(), 1, file.sopInstanceUid);
  for (const core::DicomTag& t : {core::tag::ImagePositionPatient, core::tag::ImageOrientationPatient,
                                  core::tag::PixelSpacing, core::tag::SliceThickness, core::tag::SliceLocation,
                                  core::tag::RescaleIntercept, core::tag::RescaleSlope, core::tag::RescaleType})
    ds.Remove(gdcmTag(t));
  const bool ct = o.modality == Modality::CT;
  putString(ds, core::tag::SOPClassUID, gdcm::VR::UI, truth.sopClassUid);
  putString(ds, core::tag::ImageType, gdcm::VR::CS,
            ct ? "ORIGINAL\\PRIMARY\\AXIAL\\NONE" : "ORIGINAL\\PRIMARY\\M\\NONE");
  putString(ds, core::tag::NumberOfFrames, gdcm::VR::IS, std::to_string(frames));

  const std::string dimensionUid = generateUid();
  gdcm::DataSet organization;
  putString(organization, core::tag::DimensionOrganizationUID, gdcm::VR::UI, dimensionUid);
  putSequence(ds, core::tag::DimensionOrganizationSequence, {organization});
  gdcm::DataSet index = organization;
  gdcm::Attribute<core::tag::DimensionIndexPointer.group, core::tag::DimensionIndexPointer.element> pointer;  // the dimension is InStackPositionNumber ...
  pointer.SetValue(gdcmTag(core::tag::InStackPositionNumber));
  index.Replace(pointer.GetAsDataElement());
  gdcm::Attribute<core::tag::FunctionalGroupPointer.group, core::tag::FunctionalGroupPointer.element> group;    // ... found in the Frame Content Sequence
  group.SetValue(gdcmTag(core::tag::FrameContentSequence));
  index.Replace(group.GetAsDataElement());
  putSequence(ds, core::tag::DimensionIndexSequence, {index});

  gdcm::DataSet measures, orientation, transformation, shared;
  putString(measures, core::tag::PixelSpacing, gdcm::VR::DS, header.pixelSpacing);
  putString(measures, core::tag::SliceThickness, gdcm::VR::DS, header.sliceThickness);
  putString(orientation, core::tag::ImageOrientationPatient, gdcm::VR::DS, header.imageOrientation);
  putString(transformation, core::tag::RescaleIntercept, gdcm::VR::DS, header.intercept);
  putString(transformation, core::tag::RescaleSlope, gdcm::VR::DS, header.slope);
  putString(transformation, core::tag::RescaleType, gdcm::VR::LO, ct ? "HU" : "US");
  putSequence(shared, core::tag::PixelMeasuresSequence, {measures});
  putSequence(shared, core::tag::PlaneOrientationSequence, {orientation});
  putSequence(shared, core::tag::PixelValueTransformationSequence, {transformation});
  putSequence(ds, core::tag::SharedFunctionalGroupsSequence, {shared});

  std::vector<gdcm::DataSet> perFrame;
  for (int k : truth.frameSliceIndices) {
    const Vec3 p = truth.slicePositionsLps[k];
    gdcm::DataSet position, content, item;
    putString(position, core::tag::ImagePositionPatient, gdcm::VR::DS, joinDecimalStrings({p.x, p.y, p.z}));
    putString(content, core::tag::StackID, gdcm::VR::SH, "1");
    putUnsignedLong(content, core::tag::InStackPositionNumber, static_cast<uint32_t>(k + 1));
    putUnsignedLong(content, core::tag::DimensionIndexValues, static_cast<uint32_t>(k + 1));
    putSequence(item, core::tag::PlanePositionSequence, {position});
    putSequence(item, core::tag::FrameContentSequence, {content});
    perFrame.push_back(item);
  }
  putSequence(ds, core::tag::PerFrameFunctionalGroupsSequence, perFrame);

  const size_t sliceSize = static_cast<size_t>(g.dims[0]) * g.dims[1];
  std::vector<uint16_t> pixels(sliceSize * frames);
  for (int f = 0; f < frames; ++f) {
    const int32_t* stored = truth.storedValues.data() + sliceSize * truth.frameSliceIndices[f];
    for (size_t n = 0; n < sliceSize; ++n) pixels[sliceSize * f + n] = pixelWord(stored[n], o);
  }
  ds.Replace(pixelData(pixels, g, frames, o));
  writeFile(file.path, ds, o);
}

void appendInt32(std::string& out, int32_t value) {
  const uint32_t v = static_cast<uint32_t>(value);
  for (int b = 0; b < 4; ++b) out += static_cast<char>((v >> (8 * b)) & 0xFF);
}

struct CsaElement {
  std::string name, vr;
  std::vector<std::string> values;
};

// A CSA header in Siemens' SV10 layout: "SV10", bytes 4 3 2 1, element count, 77; per element a
// 64-byte name, VM, 4-byte VR, SyngoDT, item count, 77; per item four int32 (length,
// length, 77, length), then the NUL-terminated text padded to 4 bytes.
std::string csaHeader(const std::vector<CsaElement>& elements) {
  std::string out("SV10\4\3\2\1", 8);
  appendInt32(out, static_cast<int32_t>(elements.size()));
  appendInt32(out, 77);
  for (const CsaElement& e : elements) {
    std::string name = e.name, vr = e.vr;
    name.resize(64, '\0');
    vr.resize(4, '\0');
    out += name;
    appendInt32(out, static_cast<int32_t>(e.values.size()));
    out += vr;
    appendInt32(out, 0);
    appendInt32(out, static_cast<int32_t>(e.values.size()));
    appendInt32(out, 77);
    for (const std::string& v : e.values) {
      const int32_t length = static_cast<int32_t>(v.size() + 1);
      for (int32_t x : {length, length, 77, length}) appendInt32(out, x);
      out += v;
      out.append(static_cast<size_t>(4 - v.size() % 4), '\0');  // the NUL, then padding to 4
    }
  }
  return out;
}

void putBytes(gdcm::DataSet& ds, const core::DicomTag& tag, gdcm::VR vr, std::string bytes) {
  if (bytes.size() % 2) bytes += '\0';
  gdcm::DataElement de(gdcmTag(tag));
  de.SetVR(vr);
  de.SetByteValue(bytes.data(), static_cast<uint32_t>(bytes.size()));
  ds.Replace(de);
}

// One Siemens mosaic file of every slice. Updates the truth's geometry to what the encoded
// mosaic header says (see SeriesTruth::grid).
void writeMosaic(const SliceHeader& header, SeriesTruth& truth, const WrittenFile& file, double sliceSpacingMm,
                 const SeriesOptions& o) {
  core::Grid& g = truth.grid;
  const int nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  int perRow = 1;
  while (perRow * perRow < nz) ++perRow;
  const Vec3 row = column(g.direction, 0), col = column(g.direction, 1);
  const Vec3 normal = normalized(cross(row, col));
  const Vec3 k = dot(column(g.direction, 2), normal) > 0 ? normal : -1.0 * normal;
  // Siemens' position: the mosaic as one image whose centre is the first tile's centre.
  const Vec3 toFirstTile = ((perRow - 1) * nx / 2.0 * g.spacingMm.x) * row + ((perRow - 1) * ny / 2.0 * g.spacingMm.y) * col;
  const Vec3 corner = encodedVector(truth.slicePositionsLps.front() - toFirstTile);
  g.originLps = corner + toFirstTile;
  g.spacingMm.z = encodedDecimal(sliceSpacingMm);
  g.direction[2] = k.x;
  g.direction[5] = k.y;
  g.direction[8] = k.z;
  for (int s = 0; s < nz; ++s) truth.slicePositionsLps[s] = g.originLps + (s * g.spacingMm.z) * k;

  gdcm::DataSet ds = header.build(0, 1, file.sopInstanceUid);
  putString(ds, core::tag::ImageType, gdcm::VR::CS, "ORIGINAL\\PRIMARY\\M\\ND\\MOSAIC");
  putString(ds, core::tag::Manufacturer, gdcm::VR::LO, "SIEMENS");
  putString(ds, core::tag::SpacingBetweenSlices, gdcm::VR::DS, formatDecimalString(sliceSpacingMm));
  putString(ds, core::tag::ImagePositionPatient, gdcm::VR::DS, joinDecimalStrings({corner.x, corner.y, corner.z}));
  putString(ds, core::tag::SliceLocation, gdcm::VR::DS, formatDecimalString(dot(corner, normal)));
  putUnsignedShort<core::tag::Rows>(ds, static_cast<uint16_t>(perRow * ny));
  putUnsignedShort<core::tag::Columns>(ds, static_cast<uint16_t>(perRow * nx));
  if (o.siemensMosaic != SiemensMosaic::CsaHeader) {
    putString(ds, core::tag::SiemensMrHeaderCreator, gdcm::VR::LO, "SIEMENS MR HEADER");
    const char count[2] = {static_cast<char>(nz & 0xFF), static_cast<char>(nz >> 8)};
    putBytes(ds, core::tag::SiemensNumberOfImagesInMosaic, gdcm::VR::US, std::string(count, 2));
  }
  if (o.siemensMosaic != SiemensMosaic::PrivateTag) {
    putString(ds, core::tag::SiemensCsaHeaderCreator, gdcm::VR::LO, "SIEMENS CSA HEADER");
    putBytes(ds, core::tag::SiemensCsaImageHeaderInfo, gdcm::VR::OB,
             csaHeader({{"EchoLinePosition", "IS", {"32"}},
                        {"NumberOfImagesInMosaic", "US", {std::to_string(nz)}},
                        {"SliceNormalVector", "FD", {formatDecimalString(k.x), formatDecimalString(k.y),
                                                     formatDecimalString(k.z)}}}));
  }

  const size_t mosaicColumns = static_cast<size_t>(perRow) * nx;
  std::vector<uint16_t> pixels(mosaicColumns * perRow * ny, 0);  // blank tiles stay 0
  for (int s = 0; s < nz; ++s) {
    const int32_t* stored = truth.storedValues.data() + int64_t{nx} * ny * s;
    const size_t tileRow = static_cast<size_t>(s / perRow), tileColumn = static_cast<size_t>(s % perRow);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        pixels[(tileRow * ny + j) * mosaicColumns + tileColumn * nx + i] = pixelWord(stored[j * nx + i], o);
  }
  core::Grid image = g;
  image.dims = {perRow * nx, perRow * ny, 1};
  ds.Replace(pixelData(pixels, image, 1, o));
  writeFile(file.path, ds, o);
}

}  // namespace

const char* transferSyntaxUid(TransferSyntax syntax) {
  return gdcm::TransferSyntax::GetTSString(gdcmSyntax(syntax));
}

core::Grid withGantryTilt(const core::Grid& axial, double tiltDeg) {
  const double t = tiltDeg * 3.14159265358979323846 / 180.0;
  core::Grid g = axial;
  const Vec3 column{0, std::cos(t), -std::sin(t)};
  g.direction[1] = column.x;
  g.direction[4] = column.y;
  g.direction[7] = column.z;
  return g;
}

namespace {

// Identity and geometry as encoded: every DS value is what a reader decodes.
SeriesTruth encodedTruth(const core::Grid& g, const SeriesOptions& o) {
  SeriesTruth truth;
  truth.studyUid = o.studyUid.empty() ? generateUid() : o.studyUid;
  truth.seriesUid = o.seriesUid.empty() ? generateUid() : o.seriesUid;
  truth.frameOfReferenceUid = o.frameOfReferenceUid.empty() ? generateUid() : o.frameOfReferenceUid;
  if (o.enhancedMultiFrame)
    truth.sopClassUid = o.modality == Modality::CT ? kEnhancedCtImageStorage : kEnhancedMrImageStorage;
  else
    truth.sopClassUid = o.modality == Modality::CT ? kCtImageStorage : kMrImageStorage;
  truth.transferSyntaxUid = transferSyntaxUid(o.transferSyntax);

  const int nz = g.dims[2];
  const Vec3 row = encodedVector(column(g.direction, 0)), col = encodedVector(column(g.direction, 1));
  for (int k = 0; k < nz; ++k) truth.slicePositionsLps.push_back(encodedVector(g.indexToLps(0, 0, k)));
  truth.grid.dims = g.dims;
  truth.grid.originLps = truth.slicePositionsLps.front();
  truth.grid.spacingMm = {encodedDecimal(g.spacingMm.x), encodedDecimal(g.spacingMm.y), g.spacingMm.z};
  Vec3 kAxis = normalized(cross(row, col));
  if (nz > 1) {
    const Vec3 step = (1.0 / (nz - 1)) * (truth.slicePositionsLps.back() - truth.slicePositionsLps.front());
    truth.grid.spacingMm.z = norm(step);
    kAxis = normalized(step);
  }
  truth.grid.direction = {row.x, col.x, kAxis.x, row.y, col.y, kAxis.y, row.z, col.z, kAxis.z};
  truth.rescaleSlope = encodedDecimal(o.rescaleSlope);
  truth.rescaleIntercept = encodedDecimal(o.rescaleIntercept);
  return truth;
}

// Stored values, quantised against the encoded rescale so that stored * slope + intercept
// is the closest representable value, clamped to what the pixel format holds.
std::vector<int32_t> storedValues(const Voxels& voxels, const SeriesTruth& truth, const SeriesOptions& o) {
  const double lo = o.signedPixels ? -std::ldexp(1.0, o.bitsStored - 1) : 0.0;
  const double hi = o.signedPixels ? std::ldexp(1.0, o.bitsStored - 1) - 1 : std::ldexp(1.0, o.bitsStored) - 1;
  const auto& d = voxels.grid.dims;
  std::vector<int32_t> out(static_cast<size_t>(voxels.grid.voxelCount()));
  size_t n = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const double s = std::round((voxels.at(i, j, k) - truth.rescaleIntercept) / truth.rescaleSlope);
        out[n++] = static_cast<int32_t>(std::clamp(s, lo, hi));
      }
  return out;
}

std::vector<int> instanceNumbers(int nz, const SeriesOptions& o) {
  std::vector<int> instance(nz);
  const std::vector<int> shuffled = permutation(nz, o.seed);
  for (int k = 0; k < nz; ++k)
    instance[k] = o.instanceOrder == InstanceOrder::Ascending  ? k + 1
                  : o.instanceOrder == InstanceOrder::Reversed ? nz - k
                                                               : shuffled[k] + 1;
  return instance;
}

}  // namespace

SeriesTruth writeSeries(const Voxels& voxels, const SeriesOptions& o, const std::string& outDir) {
  validate(voxels, o);
  const core::Grid& g = voxels.grid;
  const int nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  SeriesTruth truth = encodedTruth(g, o);
  truth.storedValues = storedValues(voxels, truth, o);

  const core::Grid& t = truth.grid;
  const Vec3 row = column(t.direction, 0), col = column(t.direction, 1);
  const Vec3 normal = normalized(cross(row, col));
  SliceHeader header{o,
                     truth,
                     joinDecimalStrings({row.x, row.y, row.z, col.x, col.y, col.z}),
                     joinDecimalStrings({truth.grid.spacingMm.y, truth.grid.spacingMm.x}),
                     formatDecimalString(std::abs(dot(t.spacingMm.z * column(t.direction, 2), normal))),
                     formatDecimalString(o.rescaleSlope),
                     formatDecimalString(o.rescaleIntercept),
                     normal};

  const std::vector<int> instance = instanceNumbers(nz, o);
  const std::vector<int> nameOrder = permutation(nz, o.seed ^ 0x5EEDF11Eull);

  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (!fs::is_directory(outDir)) throw std::runtime_error("cannot create directory " + outDir);

  auto missing = [&o](int k) {
    return std::find(o.missingSlices.begin(), o.missingSlices.end(), k) != o.missingSlices.end();
  };
  if (o.siemensMosaic != SiemensMosaic::None) {
    const std::string sopUid = generateUid();
    const std::string path = (fs::path(outDir) / fileName(o, 1, sopUid)).string();
    if (fs::exists(path)) throw std::runtime_error("refusing to overwrite " + path);
    truth.files.push_back({path, -1, 1, sopUid});
    writeMosaic(header, truth, truth.files.front(), g.spacingMm.z, o);
    return truth;
  }
  if (o.enhancedMultiFrame) {
    std::vector<int> byInstance(nz);
    for (int k = 0; k < nz; ++k) byInstance[instance[k] - 1] = k;
    for (int k : byInstance)
      if (!missing(k)) truth.frameSliceIndices.push_back(k);
    if (truth.frameSliceIndices.empty()) throw std::runtime_error("every slice is missing; nothing written");
    const std::string sopUid = generateUid();
    const std::string path = (fs::path(outDir) / fileName(o, 1, sopUid)).string();
    if (fs::exists(path)) throw std::runtime_error("refusing to overwrite " + path);
    truth.files.push_back({path, -1, 1, sopUid});
    writeEnhanced(header, truth, truth.files.front(), o);
    return truth;
  }

  // Plan every file first so that nothing is written when any name is taken.
  for (int k = 0; k < nz; ++k) {
    if (missing(k)) continue;
    const std::string sopUid = generateUid();
    const int number = o.fileNaming == FileNaming::Shuffled ? nameOrder[k] + 1 : instance[k];
    const std::string path = (fs::path(outDir) / fileName(o, number, sopUid)).string();
    if (fs::exists(path)) throw std::runtime_error("refusing to overwrite " + path);
    truth.files.push_back({path, k, instance[k], sopUid});
  }
  if (truth.files.empty()) throw std::runtime_error("every slice is missing; nothing written");

  std::vector<uint16_t> pixels(static_cast<size_t>(nx) * ny);
  for (const WrittenFile& f : truth.files) {
    const int32_t* stored = truth.storedValues.data() + int64_t{nx} * ny * f.sliceIndex;
    for (size_t n = 0; n < pixels.size(); ++n) pixels[n] = pixelWord(stored[n], o);
    gdcm::DataSet ds = header.build(f.sliceIndex, f.instanceNumber, f.sopInstanceUid);
    ds.Replace(pixelData(pixels, g, 1, o));
    writeFile(f.path, ds, o);
  }
  return truth;
}

SeriesTruth writeSeries(const Phantom& phantom, const core::Grid& grid, const SeriesOptions& options,
                        const std::string& outDir) {
  VoxelizeOptions v = options.voxelize;
  v.type = core::VoxelType::Float32;
  return writeSeries(voxelize(phantom, grid, v), options, outDir);
}

}  // namespace phantom
