#include "tests/support/terminal_check.h"

#include <cstdio>

namespace testsupport {

std::string firstUnsafe(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    auto where = [&](const char* what) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      const size_t from = i < 40 ? 0 : i - 40;
      std::string context;
      for (char k : text.substr(from, 80)) context += (static_cast<unsigned char>(k) < 0x20 || static_cast<unsigned char>(k) >= 0x7f) ? '?' : k;
      return std::string(what) + " " + hex + " at byte " + std::to_string(i) + " in: " + context;
    };
    if (c == '\n' || c == '\t' || (c >= 0x20 && c < 0x7f)) {
      ++i;
      continue;
    }
    if (c < 0x20 || c == 0x7f) return where("control byte");
    size_t n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    if (n == 0 || i + n > text.size()) return where("invalid UTF-8");
    unsigned cp = c & (n == 2 ? 0x1f : n == 3 ? 0x0f : 0x07);
    for (size_t k = 1; k < n; ++k) {
      const unsigned char t = static_cast<unsigned char>(text[i + k]);
      if ((t & 0xc0) != 0x80) return where("invalid UTF-8");
      cp = (cp << 6) | (t & 0x3f);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
      return where("invalid UTF-8");
    if (cp < 0xa0) return where("C1 control");
    i += n;
  }
  return "";
}

}  // namespace testsupport
