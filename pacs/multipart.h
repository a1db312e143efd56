// A streaming parser for multipart bodies (RFC 2046), as WADO-RS returns a series
// (multipart/related; type="application/dicom"). Standard library only; fed a response
// as it arrives, it hands over each part once its closing delimiter has been seen. Input is
// untrusted: malformed bodies throw MalformedMultipart, never read out of bounds
// (fuzz/fuzz_multipart.cpp).
#pragma once
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace pacs {

struct MalformedMultipart : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The boundary parameter of a multipart Content-Type ("" when it is not multipart or has none).
std::string multipartBoundary(const std::string& contentType);

class MultipartParser {
 public:
  // headers: the part's header lines as sent (CRLF separated); body: its bytes.
  using PartHandler = std::function<void(const std::string& headers, std::string&& body)>;

  MultipartParser(const std::string& boundary, PartHandler onPart);

  void feed(const char* data, size_t size);
  // Throws MalformedMultipart unless the close delimiter arrived (a truncated response).
  void finish() const;
  bool complete() const { return state_ == State::Done; }
  int parts() const { return parts_; }

 private:
  enum class State { Preamble, AfterDelimiter, Headers, Body, Done };
  void step();

  std::string delimiter_;  // "--" + boundary
  PartHandler onPart_;
  std::string buffer_;
  size_t pos_ = 0;         // start of the bytes not consumed yet
  size_t scanFrom_ = 0;    // where the next search for a delimiter may start
  std::string headers_;
  State state_ = State::Preamble;
  int parts_ = 0;
};

}  // namespace pacs
