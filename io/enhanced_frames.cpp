#include "io/enhanced_frames.h"

#include <gdcmByteValue.h>
#include <gdcmDataElement.h>
#include <gdcmSequenceOfItems.h>

#include <cstring>

#include "io/dicom_values.h"

namespace io::detail {
namespace {

const gdcm::Tag kSharedGroups(0x5200, 0x9229), kPerFrameGroups(0x5200, 0x9230);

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
  if (macroItem(perFrame, shared, gdcm::Tag(0x0020, 0x9113), item)) {  // Plane Position
    const auto p = numbersOf(item, gdcm::Tag(0x0020, 0x0032));
    if (p.size() == 3) {
      f.positionLps = {p[0], p[1], p[2]};
      hasPosition = true;
    }
  }
  if (macroItem(perFrame, shared, gdcm::Tag(0x0020, 0x9116), item)) {  // Plane Orientation
    const auto o = numbersOf(item, gdcm::Tag(0x0020, 0x0037));
    if (o.size() == 6) {
      for (int i = 0; i < 6; ++i) f.orientation[i] = o[i];
      hasOrientation = true;
    }
  }
  f.hasGeometry = hasPosition && hasOrientation;
  if (macroItem(perFrame, shared, gdcm::Tag(0x0028, 0x9110), item)) {  // Pixel Measures
    const auto s = numbersOf(item, gdcm::Tag(0x0028, 0x0030));
    if (s.size() == 2) f.pixelSpacingMm = {s[0], s[1]};
  }
  if (macroItem(perFrame, shared, gdcm::Tag(0x0028, 0x9145), item)) {  // Pixel Value Transformation
    const auto slope = numbersOf(item, gdcm::Tag(0x0028, 0x1053));
    const auto intercept = numbersOf(item, gdcm::Tag(0x0028, 0x1052));
    if (!slope.empty() && slope[0] != 0) f.slope = slope[0];
    if (!intercept.empty()) f.intercept = intercept[0];
  }
  if (macroItem(perFrame, shared, gdcm::Tag(0x0020, 0x9111), item))  // Frame Content
    f.temporalIndex = int(integerOf(item, gdcm::Tag(0x0020, 0x9128), 0));
  // Frames that are different images under one UID: frame type, complex part, echo time.
  for (const gdcm::Tag& typeMacro : {gdcm::Tag(0x0018, 0x9226), gdcm::Tag(0x0018, 0x9329)}) {
    if (macroItem(perFrame, shared, typeMacro, item)) {
      f.kindKey += textOf(item, gdcm::Tag(0x0008, 0x9007)) + "|" + textOf(item, gdcm::Tag(0x0008, 0x9208));
    }
  }
  if (macroItem(perFrame, shared, gdcm::Tag(0x0018, 0x9114), item))  // MR Echo
    f.kindKey += "|TE=" + std::to_string(doubleOf(item, gdcm::Tag(0x0018, 0x9082)));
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
