// Malformed server answers through sightline-cli, from a small HTTP server in this test
// that answers each request with a canned response: JSON that is not QIDO JSON, a WADO-RS
// body cut off before its closing boundary, a part that is not DICOM. Each is one error
// line and a non-zero exit, and a cut-off retrieve leaves no file under a temporary name.
// Issue 25: an echo answered HTTP 200 with a body that is not QIDO-RS, Study Instance UIDs that
// are not UIDs (50,000,000 digits: over the answer limit; 100 digits; control bytes), and
// control bytes and invalid UTF-8 in the attributes a query shows.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <functional>
#include <thread>

#include "tests/pacs/pacs_fixture.h"
#include "tests/support/cli_run.h"
#include "tests/support/terminal_check.h"

using testsupport::ProcessResult;

namespace {

// Answers every request with respond(request line); closes each connection after it.
class CannedServer {
 public:
  explicit CannedServer(std::function<std::string(const std::string&)> respond) : respond_(std::move(respond)) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 8) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      throw std::runtime_error("cannot listen");
    }
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { serve(); });
  }
  ~CannedServer() {
    stop_ = true;
    ::shutdown(fd_, SHUT_RDWR);
    ::close(fd_);
    thread_.join();
  }
  int port() const { return port_; }

 private:
  void serve() {
    while (!stop_) {
      const int c = ::accept(fd_, nullptr, nullptr);
      if (c < 0) return;
      std::string request;
      char buf[4096];
      while (request.find("\r\n\r\n") == std::string::npos) {
        const ssize_t n = ::read(c, buf, sizeof buf);
        if (n <= 0) break;
        request.append(buf, size_t(n));
      }
      const std::string answer = respond_(request.substr(0, request.find("\r\n")));
      for (size_t at = 0; at < answer.size();) {
        const ssize_t n = ::send(c, answer.data() + at, answer.size() - at, MSG_NOSIGNAL);  // a client may hang up
        if (n <= 0) break;
        at += size_t(n);
      }
      ::close(c);
    }
  }
  std::function<std::string(const std::string&)> respond_;
  int fd_ = -1, port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

std::string http(const std::string& contentType, const std::string& body) {
  return "HTTP/1.1 200 OK\r\nConnection: close\r\nContent-Type: " + contentType + "\r\n\r\n" + body;
}

const char kSeriesJson[] = R"([{"0020000D": {"vr": "UI", "Value": ["1.2.3"]}, "0020000E": {"vr": "UI", "Value": ["1.2.3.4"]},
                                "00201209": {"vr": "IS", "Value": [2]}}])";

std::string serversFile(int port) {
  const std::string path = pacstest::scratchFolder("malformed-servers") + "/servers.json";
  std::ofstream(path) << "{\"servers\": [{\"name\": \"odd\", \"dicomweb\": \"http://127.0.0.1:" << port << "/dicom-web\"}]}";
  return path;
}

void expectOneError(const ProcessResult& r, const std::string& says) {
  ASSERT_TRUE(testsupport::exitedInTime(r));
  EXPECT_NE(r.exitCode, 0);
  const auto errors = testsupport::linesStartingWith(r.err, "error: ");
  ASSERT_EQ(errors.size(), 1u) << r.err;
  EXPECT_NE(errors[0].find(says), std::string::npos) << errors[0];
}

TEST(PacsMalformed, JsonThatIsNotQidoIsAnError) {
  for (const char* body : {"[{\"0020000D\": 7}]", "{\"not\": \"an array\"}", "[{\"0020000D\": {\"Value\": [\"1.2\"]"}) {
    CannedServer server([&](const std::string&) { return http("application/dicom+json", body); });
    expectOneError(testsupport::runCli({"pacs", "studies", "--servers", serversFile(server.port()), "--server", "odd"}), "QIDO-RS");
  }
}

TEST(PacsMalformed, CutOffOrNonDicomRetrievesAreErrors) {
  const std::string part = "--b\r\nContent-Type: application/dicom\r\n\r\n";
  const std::string notDicom = part + "this is not a DICOM file\r\n--b--\r\n";
  const std::string cutOff = part + "DICM";  // and then the connection closes
  for (const auto& [body, says] : {std::pair{cutOff, std::string("ended early")}, {notDicom, std::string("not a DICOM file")}}) {
    CannedServer server([&](const std::string& line) {
      return line.find("/series?") != std::string::npos ? http("application/dicom+json", kSeriesJson)
                                                        : http("multipart/related; type=\"application/dicom\"; boundary=b", body);
    });
    const std::string out = pacstest::scratchFolder("malformed-get");
    expectOneError(testsupport::runCli({"pacs", "get", "--servers", serversFile(server.port()), "--server", "odd", "--series",
                                        "1.2.3.4", "--out", out}),
                   says);
    EXPECT_EQ(pacstest::filesEndingWith(out, ".partial"), 0);
    EXPECT_EQ(pacstest::filesEndingWith(out, ".dcm"), 0);
  }
}

TEST(PacsMalformed, EchoNeedsADicomWebAnswerNotAnyHttp200) {
  for (const char* body : {"<html>It works!</html>", "{\"studies\": []}"}) {
    CannedServer server([&](const std::string&) { return http("text/html", body); });
    expectOneError(testsupport::runCli({"pacs", "echo", "--servers", serversFile(server.port()), "--server", "odd"}),
                   "not as a DICOMweb server");
  }
  CannedServer honest([&](const std::string&) { return http("application/dicom+json", "[]"); });
  const ProcessResult ok = testsupport::runCli({"pacs", "echo", "--servers", serversFile(honest.port()), "--server", "odd"});
  EXPECT_EQ(ok.exitCode, 0) << ok.summary();
}

std::string studyJson(const std::string& uid, const std::string& name = "Doe^Jane") {
  return "[{\"0020000D\": {\"vr\": \"UI\", \"Value\": [\"" + uid + "\"]}, \"00100010\": {\"vr\": \"PN\", \"Value\": [{\"Alphabetic\": \"" +
         name + "\"}]}}]";
}

TEST(PacsMalformed, StudyUidsThatAreNotUidsAreRefused) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {std::string(50000000, '7'), "larger than 32 MiB"},  // 50 MB: refused by size, not printed
      {std::string(100, '1'), "not a valid UID"},
      {"1.2..3", "not a valid UID"},
      {"1.2.\\u001b[2J", "not a valid UID"}};
  for (const auto& [uid, says] : cases) {
    const std::string answer = http("application/dicom+json", studyJson(uid));
    CannedServer server([&](const std::string&) { return answer; });
    const ProcessResult r = testsupport::runCli({"pacs", "studies", "--servers", serversFile(server.port()), "--server", "odd"});
    expectOneError(r, says);
    EXPECT_EQ(r.out, "");
    EXPECT_LT(r.err.size(), 1000u);  // the value is cut, never echoed whole
    EXPECT_EQ(testsupport::firstUnsafe(r.err), "");
  }
}

TEST(PacsMalformed, QueryAnswersAreEscapedInTextAndJson) {
  // ESC, BEL, CR, DEL and U+009B as JSON escapes, and a lone surrogate (invalid once decoded).
  const std::string name = "\\u001b]0;owned\\u0007 \\u001b[31mDoe\\r\\u007f\\u009b^Jane\\ud800";
  CannedServer server([&](const std::string&) { return http("application/dicom+json", studyJson("1.2.3", name)); });
  for (const bool json : {false, true}) {
    std::vector<std::string> args = {"pacs", "studies", "--servers", serversFile(server.port()), "--server", "odd"};
    if (json) args.push_back("--json");
    const ProcessResult r = testsupport::runCli(args);
    EXPECT_EQ(r.exitCode, 0) << r.summary();
    EXPECT_NE(r.out.find("Doe"), std::string::npos) << r.out;
    EXPECT_EQ(testsupport::firstUnsafe(r.out), "") << (json ? "--json" : "text");
    EXPECT_EQ(testsupport::firstUnsafe(r.err), "");
  }
}

}  // namespace
