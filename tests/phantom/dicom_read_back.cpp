#include "tests/phantom/dicom_read_back.h"

#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmSequenceOfItems.h>

#include <cstdlib>
#include <stdexcept>

namespace phantom::test {
namespace {

uint32_t key(const gdcm::Tag& t) { return uint32_t{t.GetGroup()} << 16 | t.GetElement(); }

// Binary VRs keep their bytes; strings lose their padding. (Implicit VR files report no VR,
// so their binary values are trimmed too; the tests read those through GDCM's image API.)
bool isBinary(gdcm::VR vr) {
  for (gdcm::VR::VRType b : {gdcm::VR::US, gdcm::VR::UL, gdcm::VR::SS, gdcm::VR::SL, gdcm::VR::FL,
                             gdcm::VR::FD, gdcm::VR::AT, gdcm::VR::OB, gdcm::VR::OW, gdcm::VR::UN})
    if (vr == b) return true;
  return false;
}

// Leaf attributes of a data set; with `recurse`, also those inside its sequences.
void collect(const gdcm::DataSet& ds, bool recurse, Attributes& out) {
  const gdcm::DataSet::DataElementSet& elements = ds.GetDES();
  for (const gdcm::DataElement& de : elements) {
    if (de.GetTag() == gdcm::Tag(core::tag::PixelData.group, core::tag::PixelData.element)) continue;
    if (gdcm::SmartPointer<gdcm::SequenceOfItems> sq = de.GetValueAsSQ()) {
      if (recurse)
        for (size_t i = 1; i <= sq->GetNumberOfItems(); ++i)
          collect(sq->GetItem(i).GetNestedDataSet(), true, out);
      continue;
    }
    const gdcm::ByteValue* bv = de.GetByteValue();
    if (!bv) continue;
    std::string s(bv->GetPointer(), bv->GetLength());
    if (!isBinary(de.GetVR()))
      while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    out.emplace_back(key(de.GetTag()), s);
  }
}

std::vector<gdcm::DataSet> items(const gdcm::DataSet& ds, const core::DicomTag& t) {
  std::vector<gdcm::DataSet> out;
  const gdcm::Tag tag(t.group, t.element);
  if (!ds.FindDataElement(tag)) return out;
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(tag).GetValueAsSQ();
  if (!sq) return out;
  for (size_t i = 1; i <= sq->GetNumberOfItems(); ++i) out.push_back(sq->GetItem(i).GetNestedDataSet());
  return out;
}

}  // namespace

std::string text(const Attributes& a, const core::DicomTag& t) {
  const uint32_t wanted = uint32_t{t.group} << 16 | t.element;
  for (const auto& [tag, value] : a)
    if (tag == wanted) return value;
  return {};
}

std::vector<double> decimals(const Attributes& a, const core::DicomTag& tag) {
  std::vector<double> values;
  const std::string s = text(a, tag);
  if (s.empty()) return values;
  size_t start = 0;
  for (;;) {
    const size_t end = s.find('\\', start);
    values.push_back(std::strtod(s.substr(start, end - start).c_str(), nullptr));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return values;
}

ReadSlice readSlice(const std::string& path) {
  gdcm::ImageReader reader;
  reader.SetFileName(path.c_str());
  if (!reader.Read()) throw std::runtime_error("GDCM cannot read " + path);
  ReadSlice out;
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  out.transferSyntaxUid = reader.GetFile().GetHeader().GetDataSetTransferSyntax().GetString();
  collect(ds, false, out.attributes);
  for (const gdcm::DataSet& item : items(ds, core::tag::SharedFunctionalGroupsSequence)) collect(item, true, out.shared);
  for (const gdcm::DataSet& item : items(ds, core::tag::PerFrameFunctionalGroupsSequence)) {
    out.perFrame.emplace_back();
    collect(item, true, out.perFrame.back());
  }

  const gdcm::Image& image = reader.GetImage();
  const gdcm::PixelFormat& pf = image.GetPixelFormat();
  out.columns = static_cast<int>(image.GetDimension(0));
  out.rows = static_cast<int>(image.GetDimension(1));
  out.frames = image.GetNumberOfDimensions() > 2 ? static_cast<int>(image.GetDimension(2)) : 1;
  out.bitsAllocated = pf.GetBitsAllocated();
  out.bitsStored = pf.GetBitsStored();
  out.highBit = pf.GetHighBit();
  out.pixelRepresentation = pf.GetPixelRepresentation();
  if (out.bitsAllocated != 16) throw std::runtime_error("expected 16 bits allocated");
  std::vector<uint16_t> raw(image.GetBufferLength() / 2);
  if (!image.GetBuffer(reinterpret_cast<char*>(raw.data())))
    throw std::runtime_error("GDCM cannot decode " + path);
  const uint32_t mask = (1u << out.bitsStored) - 1, sign = 1u << (out.bitsStored - 1);
  for (uint16_t v : raw) {
    const uint32_t bits = v & mask;
    out.storedValues.push_back(out.pixelRepresentation && (bits & sign)
                                   ? static_cast<int32_t>(bits) - static_cast<int32_t>(mask + 1)
                                   : static_cast<int32_t>(bits));
  }
  return out;
}

}  // namespace phantom::test
