#include "io/enhanced_frames.h"

#include <gdcmByteValue.h>
#include <gdcmDataElement.h>
#include <gdcmSequenceOfItems.h>

#include <cstring>

#include "io/dicom_values.h"

namespace io::detail {
namespace {

const gdcm::Tag kSharedGroups = gdcmTag(core::tag::SharedFunctionalGroupsSequence),
                 kPerFrameGroups = gdcmTag(core::tag::PerFrameFunctionalGroupsSequence);

// The macro item `macro` for one frame: its own, else the shared one.
bool macroItem(const gdcm::DataSet* perFrame, const gdcm::DataSet* shared, const gdcm::Tag& macro,
               gdcm::DataSet& item) {
  if (perFrame && firstItem(*perFrame, macro, item)) return true;
  return shared && firstItem(*shared, macro, item);
}

double doubleOf(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  if (!ds.FindDataElement(tag)) return 0;
  const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
  double v = 0;
  if (bv && bv->GetLength() == sizeof v) std::memcpy(&v, bv->GetPointer(), sizeof v);
  return v;
}

FrameHeader frameFrom(const gdcm::DataSet* perFrame, const gdcm::DataSet* shared, int index) {
  FrameHeader f;
  f.frameIndex = index;
  gdcm::DataSet item;
  bool hasPosition = false, hasOrientation = false;
  if (macroItem(perFrame, shared, gdcmTag(core::tag::PlanePositionSequence), item)) {  // Plane Position
    const auto p = numbersOf(item, gdcmTag(core::tag::ImagePositionPatient));
    if (p.size() == 3) {
      f.positionLps = {p[0], p[1], p[2]};
      hasPosition = true;
    }
  }
  if (macroItem(perFrame, shared, gdcmTag(core::tag::PlaneOrientationSequence), item)) {  // Plane Orientation
    const auto o = numbersOf(item, gdcmTag(core::tag::ImageOrientationPatient));
    if (o.size() == 6) {
      for (int i = 0; i < 6; ++i) f.orientation[i] = o[i];
      hasOrientation = true;
    }
  }
  f.hasGeometry = hasPosition && hasOrientation;
  if (macroItem(perFrame, shared, gdcmTag(core::tag::PixelMeasuresSequence), item)) {  // Pixel Measures
    const auto s = numbersOf(item, gdcmTag(core::tag::PixelSpacing));
    if (s.size() == 2) f.pixelSpacingMm = {s[0], s[1]};
  }
  if (macroItem(perFrame, shared, gdcmTag(core::tag::PixelValueTransformationSequence), item)) {  // Pixel Value Transformation
    const auto slope = numbersOf(item, gdcmTag(core::tag::RescaleSlope));
    const auto intercept = numbersOf(item, gdcmTag(core::tag::RescaleIntercept));
    if (!slope.empty() && slope[0] != 0) f.slope = slope[0];
    if (!intercept.empty()) f.intercept = intercept[0];
  }
  if (macroItem(perFrame, shared, gdcmTag(core::tag::FrameContentSequence), item))  // Frame Content
    f.temporalIndex = int(integerOf(item, gdcmTag(core::tag::TemporalPositionIndex), 0));
  // Frames that are different images under one UID: frame type, complex part, echo time.
  for (const gdcm::Tag& typeMacro : {gdcmTag(core::tag::MRImageFrameTypeSequence), gdcmTag(core::tag::CTImageFrameTypeSequence)}) {
    if (macroItem(perFrame, shared, typeMacro, item)) {
      f.kindKey += textOf(item, gdcmTag(core::tag::FrameType)) + "|" + textOf(item, gdcmTag(core::tag::ComplexImageComponent));
    }
  }
  if (macroItem(perFrame, shared, gdcmTag(core::tag::MREchoSequence), item))  // MR Echo
    f.kindKey += "|TE=" + std::to_string(doubleOf(item, gdcmTag(core::tag::EffectiveEchoTime)));
  return f;
}

}  // namespace

std::vector<FrameHeader> enhancedFrames(const gdcm::DataSet& ds, int64_t numberOfFrames) {
  gdcm::SmartPointer<gdcm::SequenceOfItems> perFrame, shared;
  if (ds.FindDataElement(kPerFrameGroups)) perFrame = ds.GetDataElement(kPerFrameGroups).GetValueAsSQ();
  if (ds.FindDataElement(kSharedGroups)) shared = ds.GetDataElement(kSharedGroups).GetValueAsSQ();
  const gdcm::DataSet* sharedItem =
      (shared && shared->GetNumberOfItems() > 0) ? &shared->GetItem(1).GetNestedDataSet() : nullptr;
  std::vector<FrameHeader> frames;
  frames.reserve(size_t(numberOfFrames));
  for (int64_t i = 0; i < numberOfFrames; ++i) {
    const bool own = perFrame && uint64_t(i) < perFrame->GetNumberOfItems();
    const gdcm::DataSet* item = own ? &perFrame->GetItem(size_t(i) + 1).GetNestedDataSet() : nullptr;
    frames.push_back(frameFrom(item, sharedItem, int(i)));
  }
  return frames;
}

}  // namespace io::detail
