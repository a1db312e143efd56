#include "cli/json_text.h"

#include "core/utf8.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "cli/terminal_text.h"

namespace cli {

namespace {

void appendEscaped(std::string& out, const std::string& s) {
  out += '"';
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\b') {
      out += "\\b";
    } else if (c == '\f') {
      out += "\\f";
    } else if (c < 0x20 || c == 0x7F) {
      char e[8];
      std::snprintf(e, sizeof e, "\\u%04x", c);
      out += e;
    } else if (c >= 0x80) {
      unsigned cp = 0;
      const size_t n = core::utf8At(s, i, cp);
      if (n == 0) {
        out += "\xEF\xBF\xBD";  // U+FFFD for the invalid byte
        ++i;
      } else if (cp < 0xA0) {  // C1 controls: escaped, so a terminal showing the JSON never sees them raw
        char e[8];
        std::snprintf(e, sizeof e, "\\u%04x", cp);
        out += e;
        i += n;
      } else {
        out.append(s, i, n);
        i += n;
      }
      continue;
    } else {
      out += char(c);
    }
    ++i;
  }
  out += '"';
}

}  // namespace

void JsonWriter::newline() {
  out_ += '\n';
  out_.append(4 * members_.size(), ' ');
}

void JsonWriter::beforeValue() {
  if (afterKey_) {
    afterKey_ = false;
    return;
  }
  if (members_.empty()) return;
  if (members_.back()++ > 0) out_ += ',';
  newline();
}

void JsonWriter::key(const std::string& name) {
  beforeValue();
  appendEscaped(out_, name);
  out_ += ": ";
  afterKey_ = true;
}

void JsonWriter::beginObject() {
  beforeValue();
  out_ += '{';
  members_.push_back(0);
}

void JsonWriter::beginArray() {
  beforeValue();
  out_ += '[';
  members_.push_back(0);
}

void JsonWriter::close(char bracket) {
  members_.pop_back();
  newline();  // also when empty, as Qt writes "[\n    ]"
  out_ += bracket;
  if (members_.empty()) out_ += '\n';
}

void JsonWriter::endObject() { close('}'); }
void JsonWriter::endArray() { close(']'); }

void JsonWriter::value(const std::string& s) {
  beforeValue();
  appendEscaped(out_, s);
}

void JsonWriter::value(bool b) {
  beforeValue();
  out_ += b ? "true" : "false";
}

void JsonWriter::value(double x) {
  beforeValue();
  if (!std::isfinite(x)) {
    out_ += "null";
    return;
  }
  char buf[32];
  // Integral values below 2^53 as integers (512, not 512.0 or 5.12e+02), the rest shortest.
  const auto r = std::fabs(x) < 9007199254740992.0 && x == std::trunc(x)
                     ? std::to_chars(buf, buf + sizeof buf, static_cast<long long>(x))
                     : std::to_chars(buf, buf + sizeof buf, x);
  out_.append(buf, r.ptr);
}

}  // namespace cli
