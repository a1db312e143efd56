#include "io/dicom_header.h"

#include <gdcmFileMetaInformation.h>
#include <gdcmReader.h>
#include <gdcmTrace.h>
#include <gdcmTransferSyntax.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "io/dicom_preflight.h"
#include "io/dicom_values.h"
#include "io/enhanced_frames.h"
#include "io/mosaic.h"

namespace io::detail {
namespace {


enum class PixelData { Absent, Native, Encapsulated };

// GDCM stops right after the PixelData element header (its value skipped). Reads that header
// back (from the bytes the preflight read, else from the file) to find where the pixel bytes
// start and how many there are.
PixelData locatePixels(const std::string& path, const FileHead& head, uint64_t valueOffset, bool explicitVr,
                       PixelFormat& px) {
  const uint64_t headerBytes = explicitVr ? 12 : 8;
  if (valueOffset < headerBytes) return PixelData::Absent;
  unsigned char h[12] = {};
  if (valueOffset <= head.bytes.size()) {
    std::memcpy(h, head.bytes.data() + (valueOffset - headerBytes), headerBytes);
  } else {
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(valueOffset - headerBytes));
    if (!in.read(reinterpret_cast<char*>(h), std::streamsize(headerBytes))) return PixelData::Absent;
  }
  const bool isPixelData = h[0] == 0xe0 && h[1] == 0x7f && h[2] == 0x10 && h[3] == 0x00;
  if (!isPixelData) return PixelData::Absent;
  const unsigned char* len = h + headerBytes - 4;
  const uint32_t n = uint32_t(len[0]) | uint32_t(len[1]) << 8 | uint32_t(len[2]) << 16 | uint32_t(len[3]) << 24;
  if (n == 0xffffffffu) {
    px.encapsulatedOffset = valueOffset;
    return PixelData::Encapsulated;
  }
  px.pixelDataOffset = valueOffset;
  px.pixelDataBytes = n;
  return PixelData::Native;
}

// A read-only stream over bytes in memory, for GDCM's parser (which seeks and tells).
class MemoryBuffer : public std::streambuf {
 public:
  explicit MemoryBuffer(const std::string& bytes) {
    char* begin = const_cast<char*>(bytes.data());  // never written: the stream is input only
    setg(begin, begin, begin + bytes.size());
  }

 protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
    const off_type base = dir == std::ios_base::beg ? 0 : dir == std::ios_base::cur ? gptr() - eback() : egptr() - eback();
    const off_type to = base + off;
    if (to < 0 || to > egptr() - eback()) return pos_type(off_type(-1));
    setg(eback(), eback() + to, egptr());
    return pos_type(to);
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override {
    return seekoff(off_type(pos), std::ios_base::beg, which);
  }
};

FrameHeader classicFrame(const gdcm::DataSet& ds) {
  FrameHeader f;
  const auto position = numbersOf(ds, gdcmTag(core::tag::ImagePositionPatient));
  const auto orientation = numbersOf(ds, gdcmTag(core::tag::ImageOrientationPatient));
  if (position.size() == 3 && orientation.size() == 6) {
    f.positionLps = {position[0], position[1], position[2]};
    for (int i = 0; i < 6; ++i) f.orientation[i] = orientation[i];
    f.hasGeometry = true;
  }
  auto spacing = numbersOf(ds, gdcmTag(core::tag::PixelSpacing));
  if (spacing.size() != 2) spacing = numbersOf(ds, gdcmTag(core::tag::ImagerPixelSpacing));  // Imager Pixel Spacing
  if (spacing.size() == 2) f.pixelSpacingMm = {spacing[0], spacing[1]};
  const auto slope = numbersOf(ds, gdcmTag(core::tag::RescaleSlope));
  const auto intercept = numbersOf(ds, gdcmTag(core::tag::RescaleIntercept));
  if (!slope.empty() && slope[0] != 0) f.slope = slope[0];
  if (!intercept.empty()) f.intercept = intercept[0];
  f.temporalIndex = int(integerOf(ds, gdcmTag(core::tag::TemporalPositionIdentifier), 0));  // Temporal Position Identifier
  f.kindKey = "echo=" + textOf(ds, gdcmTag(core::tag::EchoNumbers));
  return f;
}

// Geometry that would poison every later computation (NaN, absurd or degenerate values,
// as damaged or hostile files carry) is dropped, so the stack falls back to its documented
// defaults with a warning instead.
void dropUnusableGeometry(FrameHeader& f) {
  const auto& o = f.orientation;
  const double rowNorm = std::hypot(o[0], o[1], o[2]), colNorm = std::hypot(o[3], o[4], o[5]);
  const double cosine = (o[0] * o[3] + o[1] * o[4] + o[2] * o[5]) / (rowNorm * colNorm);
  const core::Vec3& p = f.positionLps;
  const bool positionOk = std::abs(p.x) < 1e7 && std::abs(p.y) < 1e7 && std::abs(p.z) < 1e7;  // within 10 km, not NaN
  const bool orientationOk = rowNorm > 1e-3 && rowNorm < 1e3 && colNorm > 1e-3 && colNorm < 1e3 &&
                             std::abs(cosine) < 0.5;  // two distinct axes, not parallel
  if (!positionOk || !orientationOk) {
    f.hasGeometry = false;
    f.positionLps = {0, 0, 0};
    f.orientation = {1, 0, 0, 0, 1, 0};
  }
  for (double& s : f.pixelSpacingMm) {
    if (!(s > 1e-6 && s < 1e6)) {
      f.pixelSpacingInvalid = true;
      f.pixelSpacingMm = {1, 1};
    }
  }
}

core::Vec3 sliceNormal(const std::array<double, 6>& o) { return core::cross({o[0], o[1], o[2]}, {o[3], o[4], o[5]}); }

// Where the frames of a classic (non-enhanced) multi-frame image lie along the slice normal,
// in mm from ImagePositionPatient: GridFrameOffsetVector (RT dose), else frames
// SpacingBetweenSlices apart. Empty when neither is given (cine: all frames at one place).
std::vector<double> classicFrameOffsetsMm(const gdcm::DataSet& ds, int64_t frames) {
  if (frames < 2) return {};
  std::vector<double> offsets = numbersOf(ds, gdcmTag(core::tag::GridFrameOffsetVector));
  if (offsets.size() == size_t(frames)) {
    // Relative (first value 0) or absolute z positions: both measured from frame 0.
    const double first = offsets[0];
    for (double& o : offsets) o -= first;
    return offsets;
  }
  const std::vector<double> spacing = numbersOf(ds, gdcmTag(core::tag::SpacingBetweenSlices));
  if (spacing.empty() || !(spacing[0] > 0) || !(spacing[0] < 1e6)) return {};
  offsets.clear();
  for (int64_t i = 0; i < frames; ++i) offsets.push_back(double(i) * spacing[0]);
  return offsets;
}

}  // namespace

HeaderStatus readDicomHeader(const std::string& path, DicomFileHeader& out, std::string& why) {
  // GDCM prints vendor quirks (inconsistent private VRs) to stderr; the loader reports what
  // matters itself.
  static const bool quiet = (gdcm::Trace::WarningOff(), gdcm::Trace::ErrorOff(), gdcm::Trace::DebugOff(), true);
  (void)quiet;
  FileHead head;
  if (!passesPreflight(path, why, false, &head)) return HeaderStatus::NotDicom;
  gdcm::Reader reader;
  const gdcm::Tag pixelData = gdcmTag(core::tag::PixelData);
  // The header from the preflight's bytes when they hold it all (the common case: one or two
  // reads per file instead of GDCM's own), else from the file.
  MemoryBuffer memory(head.bytes);
  std::istream memoryStream(&memory);
  if (head.holdsHeader()) {
    reader.SetStream(memoryStream);
  } else {
    reader.SetFileName(path.c_str());
  }
  if (!reader.ReadUpToTag(pixelData, {pixelData})) {
    why = "not a DICOM file";
    return HeaderStatus::NotDicom;
  }
  const gdcm::File& file = reader.GetFile();
  const gdcm::DataSet& ds = file.GetDataSet();
  const gdcm::TransferSyntax ts = file.GetHeader().GetDataSetTransferSyntax();
  const bool bigEndian = ts.GetSwapCode() == gdcm::SwapCode::BigEndian;

  out = DicomFileHeader{};
  out.path = path;
  out.sopClassUid = textOf(ds, gdcmTag(core::tag::SOPClassUID));
  out.seriesUid = textOf(ds, gdcmTag(core::tag::SeriesInstanceUID));
  out.description = textOf(ds, gdcmTag(core::tag::SeriesDescription));
  out.modality = textOf(ds, gdcmTag(core::tag::Modality));
  out.localizer = textOf(ds, gdcmTag(core::tag::ImageType)).find("LOCALIZER") != std::string::npos;
  StudyIdentity& id = out.identity;
  id.patientName = textOf(ds, gdcmTag(core::tag::PatientName));
  id.patientId = textOf(ds, gdcmTag(core::tag::PatientID));
  id.patientBirthDate = textOf(ds, gdcmTag(core::tag::PatientBirthDate));
  id.patientSex = textOf(ds, gdcmTag(core::tag::PatientSex));
  id.patientAge = textOf(ds, gdcmTag(core::tag::PatientAge));
  id.studyUid = textOf(ds, gdcmTag(core::tag::StudyInstanceUID));
  id.studyDate = textOf(ds, gdcmTag(core::tag::StudyDate));
  id.studyTime = textOf(ds, gdcmTag(core::tag::StudyTime));
  id.studyDescription = textOf(ds, gdcmTag(core::tag::StudyDescription));
  id.accessionNumber = textOf(ds, gdcmTag(core::tag::AccessionNumber));
  id.institution = textOf(ds, gdcmTag(core::tag::InstitutionName));
  id.seriesNumber = textOf(ds, gdcmTag(core::tag::SeriesNumber));
  id.seriesDate = textOf(ds, gdcmTag(core::tag::SeriesDate));
  id.seriesTime = textOf(ds, gdcmTag(core::tag::SeriesTime));
  id.frameOfReferenceUid = textOf(ds, gdcmTag(core::tag::FrameOfReferenceUID));
  out.instanceNumber = int(integerOf(ds, gdcmTag(core::tag::InstanceNumber), 0));
  out.acquisitionNumber = int(integerOf(ds, gdcmTag(core::tag::AcquisitionNumber), 0));

  PixelFormat& px = out.pixels;
  px.rows = int(integerOf(ds, gdcmTag(core::tag::Rows), 0));
  px.columns = int(integerOf(ds, gdcmTag(core::tag::Columns), 0));
  if (px.rows <= 0 || px.columns <= 0 || out.seriesUid.empty()) {
    why = "no image in DICOM file";
    return HeaderStatus::NotImage;
  }
  px.samplesPerPixel = int(integerOf(ds, gdcmTag(core::tag::SamplesPerPixel), 1));
  px.bitsAllocated = int(integerOf(ds, gdcmTag(core::tag::BitsAllocated), 0));
  px.bitsStored = int(integerOf(ds, gdcmTag(core::tag::BitsStored), px.bitsAllocated));
  px.isSigned = integerOf(ds, gdcmTag(core::tag::PixelRepresentation), 0) == 1;
  px.monochrome1 = textOf(ds, gdcmTag(core::tag::PhotometricInterpretation)) == "MONOCHROME1";
  px.numberOfFrames = std::max<int64_t>(1, integerOf(ds, gdcmTag(core::tag::NumberOfFrames), 1));
  px.transferSyntaxUid = textOf(file.GetHeader(), gdcmTag(core::tag::TransferSyntaxUID));
  if (px.transferSyntaxUid.empty()) px.transferSyntaxUid = "1.2.840.10008.1.2";  // no meta header: implicit LE

  // Native little endian pixels are read in place later; other syntaxes go through GDCM.
  const bool littleEndianNative = !ts.IsEncapsulated() && !bigEndian &&
                                  ts != gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian;
  if (littleEndianNative || ts.IsEncapsulated()) {
    const PixelData found = locatePixels(path, head, reader.GetStreamCurrentPosition(), ts.IsExplicit(), px);
    if (found == PixelData::Absent) {
      why = "no pixel data in DICOM file";
      return HeaderStatus::NotImage;
    }
    px.nativeLittleEndian = found == PixelData::Native;
  }

  // Frames are listed one by one below: an absurd NumberOfFrames must not turn into billions
  // of entries. Each frame takes at least one byte of the file (a native frame its full size).
  const uint64_t maxFrames = px.nativeLittleEndian ? px.pixelDataBytes / std::max<uint64_t>(1, px.frameBytes())
                                                   : head.fileSize;
  if (uint64_t(px.numberOfFrames) > std::max<uint64_t>(1, maxFrames)) {
    why = "NumberOfFrames " + std::to_string(px.numberOfFrames) + " is more than the file holds";
    return HeaderStatus::NotImage;
  }

  out.enhanced = ds.FindDataElement(gdcmTag(core::tag::PerFrameFunctionalGroupsSequence));
  if (out.enhanced) {
    out.frames = enhancedFrames(ds, px.numberOfFrames);
  } else {
    FrameHeader first = classicFrame(ds);
    dropUnusableGeometry(first);  // before tiles are placed from it
    const MosaicHeader mosaic = readMosaicHeader(ds, px, first);
    out.mosaic = mosaic.layout;
    out.mosaicWarning = mosaic.warning;
    if (out.mosaic.tiles > 0) {
      out.frames = mosaicTileFrames(first, mosaic);
    } else {
      const std::vector<double> offsets = classicFrameOffsetsMm(ds, px.numberOfFrames);
      const core::Vec3 normal = sliceNormal(first.orientation);
      for (int64_t i = 0; i < px.numberOfFrames; ++i) {
        out.frames.push_back(first);
        FrameHeader& f = out.frames.back();
        f.frameIndex = int(i);
        if (!offsets.empty()) {
          f.positionLps = f.positionLps + offsets[size_t(i)] * normal;
        }
      }
    }
  }
  for (FrameHeader& f : out.frames) dropUnusableGeometry(f);
  return HeaderStatus::Image;
}

}  // namespace io::detail
