#include "cli/terminal_text.h"

#include <cstdio>

#include "core/dicom_uid.h"
#include "core/utf8.h"

namespace cli {

namespace {
std::string byteEscape(unsigned char c) {
  char s[8];
  std::snprintf(s, sizeof s, "\\x%02x", c);
  return s;
}

}  // namespace

std::string terminalSafe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == '\\') {
      out += "\\\\";
      ++i;
    } else if (c < 0x20 || c == 0x7F) {
      out += byteEscape(c);
      ++i;
    } else if (c < 0x80) {
      out += char(c);
      ++i;
    } else {
      unsigned cp = 0;
      const size_t n = core::utf8At(s, i, cp);
      if (n == 0) {
        out += byteEscape(c);
        ++i;
      } else if (cp < 0xA0) {  // C1 controls (CSI is U+009B)
        char e[8];
        std::snprintf(e, sizeof e, "\\u%04x", cp);
        out += e;
        i += n;
      } else {
        out.append(s, i, n);
        i += n;
      }
    }
  }
  return out;
}

std::string shownUid(const std::string& s) {
  if (core::isValidDicomUid(s)) return s;
  const size_t kShown = 64;
  std::string out = "'" + terminalSafe(s.substr(0, kShown)) + (s.size() > kShown ? "..." : "") + "' (not a valid UID";
  if (s.size() > kShown) out += ", " + std::to_string(s.size()) + " bytes";
  return out + ")";
}

std::string jsonTerminalSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (size_t i = 0; i < json.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(json[i]);
    const unsigned char next = i + 1 < json.size() ? static_cast<unsigned char>(json[i + 1]) : 0;
    char e[8];
    if (c == 0x7F) {
      out += "\\u007f";
    } else if (c == 0xC2 && next >= 0x80 && next <= 0x9F) {  // U+0080..U+009F in UTF-8
      std::snprintf(e, sizeof e, "\\u%04x", unsigned(next));
      out += e;
      ++i;
    } else {
      out += char(c);
    }
  }
  return out;
}

}  // namespace cli
