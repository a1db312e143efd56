#include "pacs/http_response.h"

#include <algorithm>
#include <cctype>

namespace pacs {

namespace {

const size_t kHeadLimit = 64 << 10;  // status line and header fields together
const size_t kLineLimit = 8 << 10;   // a chunk-size or trailer line

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

uint64_t decimal(const std::string& s) {
  if (s.empty() || s.size() > 18) throw MalformedHttp("HTTP answer with a Content-Length that is not a number");
  uint64_t v = 0;
  for (const char c : s) {
    if (c < '0' || c > '9') throw MalformedHttp("HTTP answer with a Content-Length that is not a number");
    v = v * 10 + uint64_t(c - '0');
  }
  return v;
}

}  // namespace

HttpResponseParser::HttpResponseParser(BodyHandler onBody) : onBody_(std::move(onBody)) {}

bool HttpResponseParser::takeLine(const char*& p, const char* end, std::string& line, size_t limit) {
  const char* nl = static_cast<const char*>(std::find(p, end, '\n'));
  pending_.append(p, size_t(nl - p));
  if (pending_.size() > limit) throw MalformedHttp("HTTP answer with an over-long chunk or trailer line");
  if (nl == end) {
    p = end;
    return false;
  }
  p = nl + 1;
  line.swap(pending_);
  pending_.clear();
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

void HttpResponseParser::parseHead() {
  // pending_: the status line and header fields, CRLF separated, without the empty line.
  head_ = Head{};
  size_t at = pending_.find("\r\n");
  const std::string status = pending_.substr(0, at);
  if (status.size() < 12 || status.compare(0, 7, "HTTP/1.") != 0 || status[8] != ' ' ||
      !std::isdigit(static_cast<unsigned char>(status[9])) || !std::isdigit(static_cast<unsigned char>(status[10])) ||
      !std::isdigit(static_cast<unsigned char>(status[11])) || (status.size() > 12 && status[12] != ' ')) {
    throw MalformedHttp("not an HTTP/1.x answer");
  }
  head_.status = (status[9] - '0') * 100 + (status[10] - '0') * 10 + (status[11] - '0');
  std::string length, coding;
  bool hasLength = false;
  while (at != std::string::npos) {
    const size_t start = at + 2;
    at = pending_.find("\r\n", start);
    const std::string field = pending_.substr(start, at == std::string::npos ? std::string::npos : at - start);
    const size_t colon = field.find(':');
    if (colon == std::string::npos || colon == 0 || field[0] == ' ' || field[0] == '\t') {
      throw MalformedHttp("HTTP answer with a malformed header field");
    }
    const std::string name = lower(field.substr(0, colon)), value = trimmed(field.substr(colon + 1));
    if (name == "content-type") {
      head_.contentType = value;
    } else if (name == "content-length") {
      if (hasLength && value != length) throw MalformedHttp("HTTP answer with two different Content-Lengths");
      hasLength = true;
      length = value;
    } else if (name == "transfer-encoding") {
      coding += (coding.empty() ? "" : ",") + lower(value);
    }
  }
  if (head_.status >= 100 && head_.status < 200) {  // an interim answer: the real head follows
    state_ = State::Head;
    return;
  }
  if (head_.status == 204 || head_.status == 304) {
    state_ = State::Done;
  } else if (!coding.empty() && coding != "identity") {
    const size_t comma = coding.rfind(',');
    if (trimmed(comma == std::string::npos ? coding : coding.substr(comma + 1)) != "chunked") {
      throw MalformedHttp("HTTP answer in a transfer coding other than chunked ('" + coding + "')");
    }
    state_ = State::ChunkSize;
  } else if (hasLength) {
    remaining_ = decimal(length);
    state_ = remaining_ ? State::Body : State::Done;
  } else {
    state_ = State::UntilClose;
  }
}

bool HttpResponseParser::feed(const char* data, size_t size) {
  const char* p = data;
  const char* const end = data + size;
  std::string line;
  while (p < end && state_ != State::Done) {
    switch (state_) {
      case State::Head: {
        const size_t old = pending_.size();
        const size_t take = std::min(size_t(end - p), kHeadLimit + 4 - std::min(old, kHeadLimit + 4));
        pending_.append(p, take);
        const size_t at = pending_.find("\r\n\r\n", old >= 3 ? old - 3 : 0);
        if (at == std::string::npos) {
          if (pending_.size() >= kHeadLimit + 4) throw MalformedHttp("HTTP answer with an over-long head");
          p += take;
          break;
        }
        p += at + 4 - old;
        pending_.resize(at);
        parseHead();
        pending_.clear();
        break;
      }
      case State::Body:
      case State::ChunkData: {
        const size_t n = size_t(std::min<uint64_t>(remaining_, uint64_t(end - p)));
        const bool more = onBody_(p, n);
        p += n;
        remaining_ -= n;
        if (remaining_ == 0) state_ = state_ == State::Body ? State::Done : State::ChunkDataEnd;
        if (!more) return false;
        break;
      }
      case State::UntilClose: {
        const bool more = onBody_(p, size_t(end - p));
        p = end;
        if (!more) return false;
        break;
      }
      case State::ChunkSize: {
        if (!takeLine(p, end, line, kLineLimit)) break;
        const std::string digits = trimmed(line.substr(0, line.find(';')));
        if (digits.empty() || digits.size() > 15) throw MalformedHttp("HTTP answer with a malformed chunk size");
        uint64_t v = 0;
        for (const char c : digits) {
          if (!std::isxdigit(static_cast<unsigned char>(c))) throw MalformedHttp("HTTP answer with a malformed chunk size");
          v = v * 16 + uint64_t(std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : std::tolower(c) - 'a' + 10);
        }
        remaining_ = v;
        state_ = v ? State::ChunkData : State::Trailers;
        break;
      }
      case State::ChunkDataEnd:
        if (!takeLine(p, end, line, kLineLimit)) break;
        if (!line.empty()) throw MalformedHttp("HTTP answer with a chunk longer than its size");
        state_ = State::ChunkSize;
        break;
      case State::Trailers:
        if (!takeLine(p, end, line, kLineLimit)) break;
        if (line.empty()) state_ = State::Done;
        break;
      case State::Done:
        break;
    }
  }
  return true;
}

void HttpResponseParser::finishAtClose() {
  if (state_ == State::UntilClose) state_ = State::Done;
  if (state_ != State::Done) throw MalformedHttp("the connection closed before the HTTP answer was complete");
}

}  // namespace pacs
