#include "io/dicom_values.h"

#include <gdcmByteValue.h>
#include <gdcmDataElement.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace io::detail {

std::string textOf(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  if (!ds.FindDataElement(tag)) return {};
  const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
  if (!bv || bv->GetLength() == 0) return {};
  std::string s(bv->GetPointer(), bv->GetLength());
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(std::string(" \t\r\n\0", 5));
  return s.substr(first, last - first + 1);
}

std::vector<double> numbersOf(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  const std::string s = textOf(ds, tag);
  std::vector<double> values;
  size_t start = 0;
  while (start <= s.size() && !s.empty()) {
    const size_t end = s.find('\\', start);
    const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
    char* stop = nullptr;
    const double v = std::strtod(part.c_str(), &stop);
    if (stop == part.c_str()) return {};
    values.push_back(v);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return values;
}

int64_t integerOf(const gdcm::DataSet& ds, const gdcm::Tag& tag, int64_t fallback) {
  if (!ds.FindDataElement(tag)) return fallback;
  const gdcm::DataElement& de = ds.GetDataElement(tag);
  const gdcm::ByteValue* bv = de.GetByteValue();
  if (!bv || bv->GetLength() == 0) return fallback;
  const gdcm::VR vr = de.GetVR();
  const uint32_t n = bv->GetLength();
  const auto* p = reinterpret_cast<const unsigned char*>(bv->GetPointer());
  // Implicit VR files carry VR::INVALID here: infer binary US/UL from the length.
  const bool text = vr == gdcm::VR::IS || vr == gdcm::VR::DS ||
                    (vr == gdcm::VR::INVALID && tag == gdcmTag(core::tag::NumberOfFrames));
  if (text) {
    const auto v = numbersOf(ds, tag);
    // Casting a NaN or out-of-range double is undefined: such text is no number.
    return v.empty() || !(std::abs(v[0]) < 9e18) ? fallback : static_cast<int64_t>(v[0]);
  }
  if (n == 2) return p[1] << 8 | p[0];
  if (n == 4) return int64_t(p[3]) << 24 | p[2] << 16 | p[1] << 8 | p[0];
  return fallback;
}

bool firstItem(const gdcm::DataSet& ds, const gdcm::Tag& tag, gdcm::DataSet& item) {
  if (!ds.FindDataElement(tag)) return false;
  gdcm::SmartPointer<gdcm::SequenceOfItems> sq = ds.GetDataElement(tag).GetValueAsSQ();
  if (!sq || sq->GetNumberOfItems() == 0) return false;
  item = sq->GetItem(1).GetNestedDataSet();
  return true;
}

}  // namespace io::detail
