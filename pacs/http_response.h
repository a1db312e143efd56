// An HTTP/1.1 response (RFC 9112) parsed as it arrives: the status line and header fields,
// then the body in whichever framing the server chose (Content-Length, chunked, or until
// the connection closes), handed on without copying. Standard library only; input is
// untrusted (fuzz/fuzz_http_response.cpp): malformed responses throw MalformedHttp, never
// read out of bounds. Used by plain_http.h for WADO-RS over http://.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace pacs {

struct MalformedHttp : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class HttpResponseParser {
 public:
  struct Head {
    int status = 0;
    std::string contentType;
  };
  // Body bytes as they arrive (after de-chunking); return false to stop.
  using BodyHandler = std::function<bool(const char* data, size_t size)>;

  explicit HttpResponseParser(BodyHandler onBody);

  // Returns false when the handler asked to stop (nothing more is read from `data`).
  bool feed(const char* data, size_t size);
  // The connection closed: throws MalformedHttp unless the response is complete (a body
  // framed by neither length nor chunks ends here, complete by definition).
  void finishAtClose();

  bool headComplete() const { return state_ != State::Head; }
  const Head& head() const { return head_; }
  bool complete() const { return state_ == State::Done; }

 private:
  enum class State { Head, Body, ChunkSize, ChunkData, ChunkDataEnd, Trailers, UntilClose, Done };
  void parseHead();
  bool takeLine(const char*& p, const char* end, std::string& line, size_t limit);

  BodyHandler onBody_;
  State state_ = State::Head;
  Head head_;
  std::string pending_;    // a head or a chunk line not complete yet
  uint64_t remaining_ = 0; // body or chunk bytes still to come
};

}  // namespace pacs
