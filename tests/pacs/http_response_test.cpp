// pacs::HttpResponseParser against answers built here with a known body: the body read
// back equals the one framed (Content-Length, chunked with extensions and trailers, until
// close), however the answer is split into reads; interim 1xx heads are skipped; a cut-off
// answer and malformed heads, lengths and chunk sizes are MalformedHttp; a handler that
// says stop is not called again.
#include <gtest/gtest.h>

#include <string>

#include "pacs/http_response.h"

namespace {

struct Read {
  int status = 0;
  std::string contentType, body;
  bool complete = false;
};

// Feeds `answer` in reads of `chunk` bytes; then, unless complete, the connection closes.
Read readAnswer(const std::string& answer, size_t chunk) {
  Read r;
  pacs::HttpResponseParser parser([&](const char* d, size_t n) {
    r.body.append(d, n);
    return true;
  });
  for (size_t at = 0; at < answer.size() && !parser.complete(); at += chunk) {
    parser.feed(answer.data() + at, std::min(chunk, answer.size() - at));
  }
  if (!parser.complete()) parser.finishAtClose();
  r.status = parser.head().status;
  r.contentType = parser.head().contentType;
  r.complete = parser.complete();
  return r;
}

std::string payload() {
  std::string p;
  for (int i = 0; i < 3000; ++i) p += char(i * 7 % 256);  // every byte value, CR and LF among them
  return p;
}

std::string chunked(const std::string& body, size_t piece) {
  std::string out;
  char size[32];
  for (size_t at = 0; at < body.size(); at += piece) {
    const size_t n = std::min(piece, body.size() - at);
    std::snprintf(size, sizeof size, "%zX", n);
    out += std::string(size) + (at == 0 ? ";ext=1" : "") + "\r\n" + body.substr(at, n) + "\r\n";
  }
  return out + "0\r\nX-Trailer: yes\r\n\r\n";
}

const char kHead[] = "HTTP/1.1 200 OK\r\nContent-Type: multipart/related; boundary=b\r\nServer: test\r\n";

TEST(HttpResponse, EveryFramingReadsTheSameBodyAtEverySplit) {
  const std::string body = payload();
  const std::string answers[] = {
      std::string(kHead) + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body + "trailing junk",
      std::string(kHead) + "transfer-encoding: Chunked\r\n\r\n" + chunked(body, 1000),
      std::string(kHead) + "Transfer-Encoding: chunked\r\n\r\n" + chunked(body, 1),
      std::string("HTTP/1.1 100 Continue\r\n\r\n") + kHead + "\r\n" + body,  // until the connection closes
  };
  for (const std::string& answer : answers) {
    for (size_t chunk : {size_t(1), size_t(2), size_t(3), size_t(7), size_t(64), size_t(4096), answer.size()}) {
      const Read r = readAnswer(answer, chunk);
      EXPECT_EQ(r.status, 200);
      EXPECT_EQ(r.contentType, "multipart/related; boundary=b");
      EXPECT_TRUE(r.body == body) << "chunk " << chunk << ", answer starting " << answer.substr(0, 80);
      EXPECT_TRUE(r.complete);
    }
  }
}

TEST(HttpResponse, StatusWithoutBody) {
  const Read r = readAnswer("HTTP/1.1 204 No Content\r\nContent-Length: 0\r\n\r\n", 5);
  EXPECT_EQ(r.status, 204);
  EXPECT_TRUE(r.body.empty());
  EXPECT_EQ(readAnswer("HTTP/1.0 401 Unauthorized\r\nContent-Length: 6\r\n\r\ndenied", 3).body, "denied");
}

TEST(HttpResponse, CutOffAndMalformedAnswersAreErrors) {
  const std::string body = payload();
  const std::string cut[] = {
      std::string(kHead) + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body.substr(0, 100),
      std::string(kHead) + "Transfer-Encoding: chunked\r\n\r\n" + chunked(body, 1000).substr(0, 1500),
      std::string(kHead) + "Transfer-Encoding: chunked\r\n\r\n" + chunked(body, 1000).substr(0, chunked(body, 1000).size() - 2),
      std::string(kHead),  // the head itself unfinished
  };
  for (const std::string& answer : cut) {
    EXPECT_THROW(readAnswer(answer, 64), pacs::MalformedHttp) << answer.size();
  }
  const std::string malformed[] = {
      "SMTP 220 hello\r\n\r\n",
      "HTTP/1.1 2x0 OK\r\n\r\n",
      "HTTP/1.1 200 OK\r\nno colon here\r\n\r\n",
      "HTTP/1.1 200 OK\r\n folded: value\r\n\r\n",
      "HTTP/1.1 200 OK\r\nContent-Length: 12a\r\n\r\n",
      "HTTP/1.1 200 OK\r\nContent-Length: 5\r\nContent-Length: 6\r\n\r\nhello!",
      "HTTP/1.1 200 OK\r\nContent-Length: 99999999999999999999\r\n\r\n",
      "HTTP/1.1 200 OK\r\nTransfer-Encoding: gzip\r\n\r\nxx",
      "HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n",
      "HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\n3\r\nabcdef\r\n0\r\n\r\n",
      "HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\nFFFFFFFFFFFFFFFFFFFF\r\n",
      "HTTP/1.1 200 OK\r\nX-Long: " + std::string(70000, 'a') + "\r\n\r\n",
      "HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\n1" + std::string(9000, '0'),
  };
  for (const std::string& answer : malformed) {
    EXPECT_THROW(readAnswer(answer, 64), pacs::MalformedHttp) << answer.substr(0, 60);
  }
}

TEST(HttpResponse, AHandlerThatSaysStopIsNotCalledAgain) {
  const std::string answer = std::string(kHead) + "Transfer-Encoding: chunked\r\n\r\n" + chunked(payload(), 10);
  int calls = 0;
  pacs::HttpResponseParser parser([&](const char*, size_t) { return ++calls < 3; });
  EXPECT_FALSE(parser.feed(answer.data(), answer.size()));
  EXPECT_EQ(calls, 3);
  EXPECT_FALSE(parser.complete());
}

}  // namespace
