#include "segment/seg_dicom.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "dcmtk/config/osconfig.h"
#include "dcmtk/dcmdata/dcdeftag.h"
#include "dcmtk/dcmdata/dcfilefo.h"
#include "dcmtk/dcmdata/dcuid.h"
#include "dcmtk/dcmfg/fgderimg.h"
#include "dcmtk/dcmfg/fgfracon.h"
#include "dcmtk/dcmfg/fgpixmsr.h"
#include "dcmtk/dcmfg/fgplanor.h"
#include "dcmtk/dcmfg/fgplanpo.h"
#include "dcmtk/dcmfg/fgseg.h"
#include "dcmtk/dcmiod/iodreferences.h"
#include "dcmtk/dcmseg/segdoc.h"
#include "dcmtk/dcmseg/segment.h"
#include "dcmtk/dcmseg/segutils.h"
#include "dcmtk/oflog/oflog.h"

#include "core/atomic_file.h"

namespace segment {
namespace {

std::string ds(double v) {
  char buf[32];
  for (int precision = 15; precision > 0; --precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::string(buf).size() <= 16) break;
  }
  return buf;
}

void check(const OFCondition& c, const std::string& what) {
  if (c.bad()) throw std::runtime_error(what + ": " + c.text());
}

struct SourceImage {
  std::string sopClass, sopInstance, path;
};

}  // namespace

void writeSegmentation(const std::string& path, const LabelMap& map, const std::vector<SegmentInfo>& segments,
                       const std::vector<std::string>& sourceFiles) {
  const core::Grid& g = map.grid;
  // dcmseg logs a warning on every write ("will not check dimension consistency"); errors are
  // reported through the conditions checked here.
  OFLog::configure(OFLogger::ERROR_LOG_LEVEL);
  if (sourceFiles.empty()) throw std::runtime_error("a DICOM Segmentation needs the series' DICOM files");
  if (g.dims[0] > 65535 || g.dims[1] > 65535) throw std::runtime_error("slices too large for a DICOM Segmentation");
  // Each source image on its slice k.
  std::map<int64_t, SourceImage> slices;
  for (const std::string& file : sourceFiles) {
    DcmFileFormat ff;
    check(ff.loadFile(file.c_str(), EXS_Unknown, EGL_noChange, 256), "cannot read " + file);
    DcmDataset* d = ff.getDataset();
    OFString cls, inst;
    Float64 x = 0, y = 0, z = 0;
    if (d->findAndGetOFString(DCM_SOPClassUID, cls).bad() || d->findAndGetOFString(DCM_SOPInstanceUID, inst).bad() ||
        d->findAndGetFloat64(DCM_ImagePositionPatient, x, 0).bad() ||
        d->findAndGetFloat64(DCM_ImagePositionPatient, y, 1).bad() ||
        d->findAndGetFloat64(DCM_ImagePositionPatient, z, 2).bad())
      throw std::runtime_error(file + " is not a single-frame image with a position (a Segmentation references those)");
    const core::Vec3 c = g.lpsToIndex({x, y, z});
    const int64_t k = std::llround(c.z);
    if (std::fabs(c.z - double(k)) > 0.05 || k < 0 || k >= g.dims[2]) continue;  // not on this grid
    slices[k] = {cls.c_str(), inst.c_str(), file};
  }
  IODGeneralEquipmentModule::EquipmentInfo equipment("Sightline", "Sightline", "1", SIGHTLINE_SEGMENT_VERSION);
  ContentIdentificationMacro content("1", "SIGHTLINE_SEG", "Grown from a WYSIWYP pick", "Sightline");
  DcmSegmentation* raw = nullptr;
  check(DcmSegmentation::createBinarySegmentation(raw, Uint16(g.dims[1]), Uint16(g.dims[0]), equipment, content),
        "cannot create the Segmentation");
  std::unique_ptr<DcmSegmentation> seg(raw);
  check(seg->importFromSourceImage(OFString(slices.empty() ? sourceFiles.front().c_str() : slices.begin()->second.path.c_str())),
        "cannot take patient and study from the series");
  char uid[100];
  check(seg->getSeries().setSeriesInstanceUID(dcmGenerateUniqueIdentifier(uid, SITE_SERIES_UID_ROOT)), "series UID");
  check(seg->getSeries().setSeriesNumber("901"), "series number");
  check(seg->getSeries().setSeriesDescription("Sightline segmentation"), "series description");
  check(seg->getSOPCommon().setSOPInstanceUID(dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT)), "SOP UID");

  // Shared: orientation (the grid's i and j directions) and pixel measures.
  FGPlaneOrientationPatient* orientation = FGPlaneOrientationPatient::createMinimal(
      ds(g.direction[0]).c_str(), ds(g.direction[3]).c_str(), ds(g.direction[6]).c_str(), ds(g.direction[1]).c_str(),
      ds(g.direction[4]).c_str(), ds(g.direction[7]).c_str());
  if (!orientation) throw std::runtime_error("cannot describe the orientation");
  std::unique_ptr<FGPlaneOrientationPatient> orientationOwner(orientation);
  check(seg->addForAllFrames(*orientation), "orientation");
  FGPixelMeasures measures;
  check(measures.setPixelSpacing((ds(g.spacingMm.y) + "\\" + ds(g.spacingMm.x)).c_str()), "pixel spacing");
  const core::Vec3 k0 = g.indexToLps(0, 0, 0), k1 = g.indexToLps(0, 0, 1);
  const core::Vec3 normal = core::normalized(core::cross(core::column(g.direction, 0), core::column(g.direction, 1)));
  const double sliceStep = std::fabs(core::dot(k1 - k0, normal));
  check(measures.setSliceThickness(ds(sliceStep).c_str()), "slice thickness");
  check(measures.setSpacingBetweenSlices(ds(sliceStep).c_str()), "spacing between slices");
  check(seg->addForAllFrames(measures), "pixel measures");

  char dimUid[100];
  dcmGenerateUniqueIdentifier(dimUid, SITE_INSTANCE_UID_ROOT);
  IODMultiframeDimensionModule& dims = seg->getDimensions();
  check(dims.addDimensionIndex(DCM_ReferencedSegmentNumber, dimUid, DCM_SegmentIdentificationSequence,
                               "ReferencedSegmentNumber"),
        "dimension");
  check(dims.addDimensionIndex(DCM_ImagePositionPatient, dimUid, DCM_PlanePositionSequence, "ImagePositionPatient"),
        "dimension");

  const int64_t nx = g.dims[0], ny = g.dims[1], plane = nx * ny;
  std::vector<Uint8> pixels(static_cast<size_t>(plane));
  for (const SegmentInfo& info : segments) {
    CodeSequenceMacro category("85756007", "SCT", "Tissue"), type("85756007", "SCT", "Tissue");
    DcmSegment* segRaw = nullptr;
    check(DcmSegment::create(segRaw, info.name.c_str(), category, type, DcmSegTypes::SAT_SEMIAUTOMATIC,
                             "Sightline WYSIWYP grow"),
          "cannot create a segment");
    Uint16 number = 0;
    check(seg->addSegment(segRaw, number), "cannot add a segment");
    for (int64_t k = 0; k < g.dims[2]; ++k) {
      bool any = false;
      const uint8_t* slice = map.voxels.data() + k * plane;
      for (int64_t n = 0; n < plane; ++n) any |= (pixels[size_t(n)] = slice[n] == info.label) != 0;
      if (!any) continue;
      const auto source = slices.find(k);
      if (source == slices.end())
        throw std::runtime_error("slice " + std::to_string(k) + " holds the segment but has no source image in the series");
      FGPlanePosPatient* position = FGPlanePosPatient::createMinimal(
          ds(g.indexToLps(0, 0, double(k)).x).c_str(), ds(g.indexToLps(0, 0, double(k)).y).c_str(),
          ds(g.indexToLps(0, 0, double(k)).z).c_str());
      std::unique_ptr<FGPlanePosPatient> positionOwner(position);
      FGFrameContent frameContent;
      check(frameContent.setDimensionIndexValues(number, 0), "dimension index");
      check(frameContent.setDimensionIndexValues(Uint32(k + 1), 1), "dimension index");
      ImageSOPInstanceReferenceMacro ref;
      check(ref.setReferencedSOPClassUID(source->second.sopClass.c_str()), "reference");
      check(ref.setReferencedSOPInstanceUID(source->second.sopInstance.c_str()), "reference");
      OFVector<ImageSOPInstanceReferenceMacro> refs;
      refs.push_back(ref);
      std::unique_ptr<FGDerivationImage> derivation(DcmSegmentation::createDerivationImageFG(refs, "Sightline region growing"));
      if (!derivation) throw std::runtime_error("cannot reference the source image of slice " + std::to_string(k));
      OFVector<FGBase*> perFrame;
      perFrame.push_back(position);
      perFrame.push_back(&frameContent);
      perFrame.push_back(derivation.get());
      check(seg->addFrame(pixels.data(), number, perFrame), "cannot add a frame");
    }
  }
  if (seg->getNumberOfFrames() == 0) throw std::runtime_error("the segmentation is empty");
  // Common Instance Reference: every source image of the series (Referenced Series Sequence).
  {
    OFVector<OFString> referenced;
    for (const auto& [k, image] : slices) referenced.push_back(image.path.c_str());
    IODReferences references;
    if (references.addFromFiles(referenced, IODReference::LEVEL_STUDY) != referenced.size())
      throw std::runtime_error("cannot reference every image of the series");
    OFString studyUid;
    seg->getStudy().getStudyInstanceUID(studyUid);
    if (seg->getCommonInstanceReference().addReferences(references, studyUid) == 0)
      throw std::runtime_error("cannot reference the series");
  }
  const std::filesystem::path partial = core::partFileOf(path);
  const OFCondition saved = seg->saveFile(partial.c_str(), EXS_LittleEndianExplicit);
  if (saved.bad()) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw std::runtime_error(path + ": cannot write (" + saved.text() + ")");
  }
  core::commitPartFile(path);
}

LabelMap readSegmentation(const std::string& path, const core::Grid& grid) {
  DcmSegmentation* raw = nullptr;
  check(DcmSegmentation::loadFile(path.c_str(), raw), "cannot read the Segmentation " + path);
  std::unique_ptr<DcmSegmentation> seg(raw);
  LabelMap map(grid);
  Uint16 rows = 0, cols = 0;
  {
    DcmFileFormat ff;
    check(ff.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, 256), "cannot read " + path);
    ff.getDataset()->findAndGetUint16(DCM_Rows, rows);
    ff.getDataset()->findAndGetUint16(DCM_Columns, cols);
  }
  if (rows != grid.dims[1] || cols != grid.dims[0]) throw std::runtime_error(path + ": frames of another size than the grid");
  FGInterface& fg = seg->getFunctionalGroups();
  for (size_t f = 0; f < seg->getNumberOfFrames(); ++f) {
    auto* pos = OFstatic_cast(FGPlanePosPatient*, fg.get(Uint32(f), DcmFGTypes::EFG_PLANEPOSPATIENT));
    auto* sg = OFstatic_cast(FGSegmentation*, fg.get(Uint32(f), DcmFGTypes::EFG_SEGMENTATION));
    if (!pos || !sg) throw std::runtime_error(path + ": frame " + std::to_string(f + 1) + " has no position or segment");
    Float64 x = 0, y = 0, z = 0;
    check(pos->getImagePositionPatient(x, y, z), "position");
    Uint16 number = 0;
    check(sg->getReferencedSegmentNumber(number), "segment number");
    const core::Vec3 c = grid.lpsToIndex({x, y, z});
    const int64_t k = std::llround(c.z);
    if (k < 0 || k >= grid.dims[2] || std::fabs(c.z - double(k)) > 0.05 || std::fabs(c.x) > 0.05 || std::fabs(c.y) > 0.05)
      throw std::runtime_error(path + ": frame " + std::to_string(f + 1) + " is not on the series' grid");
    std::unique_ptr<DcmIODTypes::Frame> unpacked(DcmSegUtils::unpackBinaryFrame(seg->getFrame(f), rows, cols));
    if (!unpacked) throw std::runtime_error(path + ": cannot unpack frame " + std::to_string(f + 1));
    const int64_t plane = grid.dims[0] * grid.dims[1];
    for (int64_t n = 0; n < plane; ++n)
      if (unpacked->pixData[n]) map.voxels[size_t(k * plane + n)] = uint8_t(number);
  }
  return map;
}

}  // namespace segment
