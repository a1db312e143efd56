// JSON text on the standard library alone, for `info --json` (sightline-info links no Qt):
// a streaming writer with Qt's indented layout (4 spaces, one member per line), numbers in
// their shortest round-trip form, strings as valid UTF-8 (an invalid byte becomes U+FFFD,
// as QString::fromStdString does).
#pragma once
#include <string>
#include <vector>

namespace cli {

class JsonWriter {
 public:
  void beginObject();
  void endObject();
  void beginArray();
  void endArray();
  void key(const std::string& name);  // inside an object, before each member's value
  void value(const std::string& s);
  void value(const char* s) { value(std::string(s)); }
  void value(double x);  // NaN and infinities, which JSON lacks, become null
  void value(bool b);
  const std::string& text() const { return out_; }  // ends with a newline once complete

 private:
  void beforeValue();
  void close(char bracket);
  void newline();

  std::string out_;
  std::vector<int> members_;  // per open object/array: how many members so far
  bool afterKey_ = false;
};

}  // namespace cli
