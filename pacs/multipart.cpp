#include "pacs/multipart.h"

#include <algorithm>
#include <cctype>

namespace pacs {

namespace {
const size_t kMaxHeaderBytes = 64 * 1024;
const size_t kMaxBoundary = 70;  // RFC 2046

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

std::string multipartBoundary(const std::string& contentType) {
  if (lower(contentType).rfind("multipart/", 0) != 0) return {};
  size_t pos = contentType.find(';');
  while (pos != std::string::npos) {
    size_t start = pos + 1;
    while (start < contentType.size() && (contentType[start] == ' ' || contentType[start] == '\t')) ++start;
    const size_t eq = contentType.find('=', start);
    if (eq == std::string::npos) return {};
    const std::string name = lower(contentType.substr(start, eq - start));
    std::string value;
    size_t end = eq + 1;
    if (end < contentType.size() && contentType[end] == '"') {
      const size_t close = contentType.find('"', end + 1);
      if (close == std::string::npos) return {};
      value = contentType.substr(end + 1, close - end - 1);
      end = close + 1;
    } else {
      end = std::min(contentType.find(';', end), contentType.size());
      value = contentType.substr(eq + 1, end - eq - 1);
      while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) value.pop_back();
    }
    if (name == "boundary") return value.size() <= kMaxBoundary ? value : std::string();
    pos = contentType.find(';', end);
  }
  return {};
}

MultipartParser::MultipartParser(const std::string& boundary, PartHandler onPart)
    : delimiter_("--" + boundary), onPart_(std::move(onPart)) {
  if (boundary.empty() || boundary.size() > kMaxBoundary) throw MalformedMultipart("multipart response without a usable boundary");
}

void MultipartParser::feed(const char* data, size_t size) {
  if (state_ == State::Done) return;  // the epilogue is ignored
  buffer_.append(data, size);
  step();
  // One erase per feed, not one per part: a chunk may hold many images.
  buffer_.erase(0, pos_);
  scanFrom_ = scanFrom_ > pos_ ? scanFrom_ - pos_ : 0;
  pos_ = 0;
}

// Indices are into buffer_; pos_ is where the unconsumed bytes start.
void MultipartParser::step() {
  for (;;) {
    const size_t left = buffer_.size() - pos_;
    switch (state_) {
      case State::Preamble: {
        // The first delimiter starts the body or follows a line break of the preamble.
        size_t at = buffer_.compare(pos_, delimiter_.size(), delimiter_) == 0 ? pos_ : std::string::npos;
        if (at == std::string::npos) {
          at = buffer_.find("\r\n" + delimiter_, std::max(scanFrom_, pos_));
          if (at != std::string::npos) at += 2;
        }
        if (at == std::string::npos) {
          if (left > kMaxHeaderBytes) throw MalformedMultipart("multipart response: no boundary in its first 64 KiB");
          scanFrom_ = buffer_.size() > delimiter_.size() + 2 ? buffer_.size() - delimiter_.size() - 2 : 0;
          return;
        }
        pos_ = at + delimiter_.size();
        state_ = State::AfterDelimiter;
        break;
      }
      case State::AfterDelimiter: {
        // "--" closes the body; otherwise optional padding, then CRLF.
        if (left < 2) return;
        if (buffer_.compare(pos_, 2, "--") == 0) {
          state_ = State::Done;
          pos_ = buffer_.size();
          return;
        }
        const size_t eol = buffer_.find("\r\n", pos_);
        if (eol == std::string::npos) {
          if (left > kMaxHeaderBytes) throw MalformedMultipart("multipart response: a delimiter line does not end");
          return;
        }
        for (size_t i = pos_; i < eol; ++i) {
          if (buffer_[i] != ' ' && buffer_[i] != '\t') throw MalformedMultipart("multipart response: text after a delimiter");
        }
        pos_ = eol + 2;
        state_ = State::Headers;
        break;
      }
      case State::Headers: {
        size_t end, skip;
        if (buffer_.compare(pos_, 2, "\r\n") == 0) {
          end = pos_;  // a part without headers
          skip = 2;
        } else {
          end = buffer_.find("\r\n\r\n", pos_);
          skip = 4;
          if (end == std::string::npos) {
            if (left > kMaxHeaderBytes) throw MalformedMultipart("multipart response: part headers longer than 64 KiB");
            return;
          }
        }
        if (end - pos_ > kMaxHeaderBytes) throw MalformedMultipart("multipart response: part headers longer than 64 KiB");
        headers_ = buffer_.substr(pos_, end - pos_);
        pos_ = end + skip;
        scanFrom_ = pos_;
        state_ = State::Body;
        break;
      }
      case State::Body: {
        const std::string marker = "\r\n" + delimiter_;
        const size_t at = buffer_.find(marker, std::max(scanFrom_, pos_));
        if (at == std::string::npos) {
          scanFrom_ = buffer_.size() >= marker.size() ? buffer_.size() - marker.size() + 1 : 0;
          return;
        }
        std::string body = buffer_.substr(pos_, at - pos_);
        pos_ = at + marker.size();
        state_ = State::AfterDelimiter;
        ++parts_;
        onPart_(headers_, std::move(body));
        break;
      }
      case State::Done:
        return;
    }
  }
}

void MultipartParser::finish() const {
  if (state_ != State::Done) {
    throw MalformedMultipart("the multipart response ended early (after " + std::to_string(parts_) +
                             " complete parts, without its closing boundary)");
  }
}

}  // namespace pacs
