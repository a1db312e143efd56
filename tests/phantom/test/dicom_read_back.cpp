#include "tests/phantom/test/dicom_read_back.h"

#include <gdcmImage.h>
#include <gdcmImageReader.h>

#include <cstdlib>
#include <stdexcept>

namespace phantom::test {

std::string ReadSlice::text(uint16_t group, uint16_t element) const {
  const uint32_t key = uint32_t{group} << 16 | element;
  for (const auto& [tag, value] : attributes)
    if (tag == key) return value;
  return {};
}

std::vector<double> ReadSlice::decimals(uint16_t group, uint16_t element) const {
  std::vector<double> values;
  const std::string s = text(group, element);
  size_t start = 0;
  while (start <= s.size() && !s.empty()) {
    const size_t end = s.find('\\', start);
    const std::string part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
    values.push_back(std::strtod(part.c_str(), nullptr));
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
  out.transferSyntaxUid = reader.GetFile().GetHeader().GetDataSetTransferSyntax().GetString();
  const gdcm::DataSet::DataElementSet& elements = reader.GetFile().GetDataSet().GetDES();
  for (const gdcm::DataElement& de : elements) {
    if (de.GetTag() == gdcm::Tag(0x7FE0, 0x0010)) continue;
    const gdcm::ByteValue* bv = de.GetByteValue();
    if (!bv) continue;
    std::string s(bv->GetPointer(), bv->GetLength());
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    out.attributes.emplace_back(uint32_t{de.GetTag().GetGroup()} << 16 | de.GetTag().GetElement(), s);
  }

  const gdcm::Image& image = reader.GetImage();
  const gdcm::PixelFormat& pf = image.GetPixelFormat();
  out.columns = static_cast<int>(image.GetDimension(0));
  out.rows = static_cast<int>(image.GetDimension(1));
  out.bitsAllocated = pf.GetBitsAllocated();
  out.bitsStored = pf.GetBitsStored();
  out.highBit = pf.GetHighBit();
  out.pixelRepresentation = pf.GetPixelRepresentation();
  out.photometric = gdcm::PhotometricInterpretation::GetPIString(image.GetPhotometricInterpretation());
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
