// The one UTF-8 decoder for text from files and servers: the terminal escaping (app/cli) and
// the GUI's untrustedText (ui/document) both walk strings with it. Standard library only.
#pragma once
#include <cstddef>
#include <string>

namespace core {

// Length of the valid UTF-8 sequence at s[i] (0 when invalid: overlong, surrogate, beyond
// U+10FFFF, truncated, or a byte below 0x80, which the caller handles) and its code point.
inline size_t utf8At(const std::string& s, size_t i, unsigned& cp) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  size_t n;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2, cp = c & 0x1F;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3, cp = c & 0x0F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4, cp = c & 0x07;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    const unsigned char t = static_cast<unsigned char>(s[i + k]);
    if ((t & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (t & 0x3F);
  }
  const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  if (overlong || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

}  // namespace core
