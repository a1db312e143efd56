#include "pacs/dicom_meta.h"

#include <cstdint>

namespace pacs {

namespace {
uint16_t u16(const std::string& b, size_t at) {
  return uint16_t(uint8_t(b[at]) | (uint8_t(b[at + 1]) << 8));
}
uint32_t u32(const std::string& b, size_t at) {
  return uint32_t(u16(b, at)) | (uint32_t(u16(b, at + 2)) << 16);
}
}  // namespace

std::string mediaStorageSopInstanceUid(const std::string& b) {
  if (b.size() < 132 || b.compare(128, 4, "DICM") != 0) return {};
  size_t at = 132;  // the meta group is always explicit VR little endian
  while (at + 8 <= b.size() && u16(b, at) == 0x0002) {
    const uint16_t element = u16(b, at + 2);
    const std::string vr = b.substr(at + 4, 2);
    size_t length, header;
    if (vr == "OB" || vr == "OW" || vr == "UN" || vr == "SQ" || vr == "UT" || vr == "UC" || vr == "UR") {
      if (at + 12 > b.size()) return {};
      length = u32(b, at + 8);
      header = 12;
    } else {
      length = u16(b, at + 6);
      header = 8;
    }
    if (length > b.size() - at - header) return {};
    if (element == 0x0003) {
      std::string uid = b.substr(at + header, length);
      while (!uid.empty() && (uid.back() == '\0' || uid.back() == ' ')) uid.pop_back();
      return uid;
    }
    at += header + length;
  }
  return {};
}

}  // namespace pacs
