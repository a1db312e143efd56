// Servers that trickle or die mid-retrieve (issue 25), through sightline-cli: a TCP proxy in
// this test stands in front of a real Orthanc and passes each connection's first bytes from
// the server at full speed, then either one byte every 2 s (a trickle: every wait is answered
// within --timeout, so only the deadline or the minimum rate can end it) or nothing more (it
// cuts the connection). Over DICOMweb and DIMSE: `pacs get` ends with one `error:` line that
// names the bound, within seconds, leaving complete images only; a cut DIMSE retrieve says
// the connection was lost after N images (it does not ask about the calling AE); DCMTK's
// multi-line condition texts reach the terminal on one line, without a literal \x0a.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "tests/support/cli_run.h"
#include "tests/support/terminal_check.h"

using pacstest::OrthancServer;
using testsupport::ProcessResult;

namespace {

int listenOnLoopback(int& port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 8) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    throw std::runtime_error("cannot listen");
  }
  port = ntohs(a.sin_port);
  return fd;
}

int connectLoopback(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(uint16_t(port));
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) throw std::runtime_error("cannot connect");
  return fd;
}

// Each accepted connection is relayed to the target; from the target, `passBytes` go at
// full speed, then a trickle (one byte every 2 s) or a cut. Bounded: every loop ends when
// the test stops the proxy or either side closes.
class TroubleProxy {
 public:
  enum class After { Trickle, Cut };
  TroubleProxy(int targetPort, size_t passBytes, After after) : target_(targetPort), pass_(passBytes), after_(after) {
    fd_ = listenOnLoopback(port_);
    accept_ = std::thread([this] { acceptLoop(); });
  }
  ~TroubleProxy() {
    stop_ = true;
    ::shutdown(fd_, SHUT_RDWR);
    ::close(fd_);
    accept_.join();
    for (auto& t : relays_) t.join();
  }
  int port() const { return port_; }

 private:
  void acceptLoop() {
    while (!stop_) {
      const int client = ::accept(fd_, nullptr, nullptr);
      if (client < 0) return;
      relays_.emplace_back([this, client] { relay(client); });
    }
  }
  void relay(int client) {
    const int server = connectLoopback(target_);
    size_t fromServer = 0;
    auto lastTrickle = std::chrono::steady_clock::now();
    std::string held;  // server bytes beyond passBytes, handed out one at a time
    char buf[65536];
    bool serverOpen = true;  // an HTTP server closes after its answer: what is held still trickles
    while (!stop_ && (serverOpen || !held.empty())) {
      pollfd p[2] = {{client, POLLIN, 0}, {serverOpen ? server : -1, POLLIN, 0}};
      if (::poll(p, 2, 100) < 0) break;
      if (p[0].revents) {
        const ssize_t n = ::recv(client, buf, sizeof buf, 0);
        if (n <= 0 || (serverOpen && ::send(server, buf, size_t(n), MSG_NOSIGNAL) != n)) break;
      }
      if (p[1].revents && held.size() < (1u << 20)) {
        const ssize_t n = ::recv(server, buf, sizeof buf, 0);
        if (n <= 0) {
          serverOpen = false;
          continue;
        }
        size_t now = 0;
        if (fromServer < pass_) now = std::min(size_t(n), pass_ - fromServer);
        if (now && ::send(client, buf, now, MSG_NOSIGNAL) != ssize_t(now)) break;
        fromServer += now;
        held.append(buf + now, size_t(n) - now);
      }
      if (fromServer >= pass_ && after_ == After::Cut) break;
      if (!held.empty() && std::chrono::steady_clock::now() - lastTrickle >= std::chrono::seconds(2)) {
        if (::send(client, held.data(), 1, MSG_NOSIGNAL) != 1) break;
        held.erase(0, 1);
        lastTrickle = std::chrono::steady_clock::now();
      }
    }
    ::close(server);
    ::close(client);
  }
  int target_, fd_ = -1, port_ = 0;
  size_t pass_;
  After after_;
  std::atomic<bool> stop_{false};
  std::thread accept_;
  std::vector<std::thread> relays_;
};

// 24 images of 64 x 64 (8 KiB each): a few pass the proxy whole before the trouble starts.
const std::array<int, 3> kDims{64, 64, 24};
const size_t kPassBytes = 40000;

pacstest::WrittenSeries* source = nullptr;
OrthancServer* orthanc = nullptr;

class HostileServer : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    if (!OrthancServer::missingReason().empty() || source) return;
    pacstest::ensureQtApplication();
    source = new pacstest::WrittenSeries(pacstest::phantomSeries("hostile-64x64x24", kDims, {}));
    orthanc = new OrthancServer(pacstest::scratchFolder("orthanc-hostile"), pacstest::seededStorage("hostile", {*source}));
  }
  static void TearDownTestSuite() {
    delete orthanc;
    delete source;
    orthanc = nullptr;
    source = nullptr;
  }
  void SetUp() override {
    if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
  }
  bool web() const { return GetParam() == "web"; }

  // sightline-cli pacs get of the series through a proxy, with `flags`.
  ProcessResult getThrough(const TroubleProxy& proxy, const std::vector<std::string>& flags, const std::string& out) {
    OrthancServer::Entries e;
    (web() ? e.httpPort : e.dicomPort) = proxy.port();
    const std::string servers = orthanc->writeServersFile(pacstest::scratchFolder("hostile-servers") + "/servers.json", e);
    std::vector<std::string> args = {"pacs", "get", "--servers", servers, "--server", GetParam(), "--series",
                                     source->seriesUid, "--out", out};
    args.insert(args.end(), flags.begin(), flags.end());
    ::setenv(OrthancServer::kPasswordEnv, OrthancServer::kPassword, 1);
    return testsupport::runCli(args, {30});
  }

  // One error line saying `says`, in time, only complete images (fewer than the series).
  void expectEndedCleanly(const ProcessResult& r, const std::string& says, double withinS, const std::string& out) {
    ASSERT_TRUE(testsupport::exitedInTime(r));
    EXPECT_NE(r.exitCode, 0);
    EXPECT_LT(r.seconds, withinS) << r.err;
    const auto errors = testsupport::linesStartingWith(r.err, "error: ");
    ASSERT_EQ(errors.size(), 1u) << r.err;
    // `says`, or one of its '|'-separated alternatives.
    bool said = false;
    for (size_t from = 0; from <= says.size();) {
      const size_t bar = std::min(says.find('|', from), says.size());
      said = said || errors[0].find(says.substr(from, bar - from)) != std::string::npos;
      from = bar + 1;
    }
    EXPECT_TRUE(said) << errors[0];
    std::printf("%s: %s\n", GetParam().c_str(), errors[0].c_str());  // the message, for the record
    EXPECT_EQ(errors[0].find("\\x0a"), std::string::npos) << errors[0];
    EXPECT_EQ(errors[0].find("calling AE"), std::string::npos) << errors[0];
    EXPECT_EQ(testsupport::firstUnsafe(r.err), "");
    EXPECT_EQ(pacstest::filesEndingWith(out, ".partial"), 0);
    const int complete = pacstest::filesEndingWith(out, ".dcm");
    EXPECT_LT(complete, int(source->files.size()));
    for (const auto& f : std::filesystem::directory_iterator(out)) {
      EXPECT_EQ(pacstest::attribute(f.path().string(), core::tag::SeriesInstanceUID), source->seriesUid) << f.path();
    }
  }
};

TEST_P(HostileServer, TheDeadlineEndsATricklingRetrieve) {
  TroubleProxy proxy(web() ? orthanc->httpPort() : orthanc->dicomPort(), kPassBytes, TroubleProxy::After::Trickle);
  const std::string out = pacstest::scratchFolder("hostile-deadline-" + GetParam());
  const ProcessResult r = getThrough(proxy, {"--timeout", "5", "--deadline", "4", "--min-rate", "0"}, out);
  expectEndedCleanly(r, "did not finish within the deadline of 4 s", 9, out);
}

TEST_P(HostileServer, TheMinimumRateEndsATricklingRetrieve) {
  TroubleProxy proxy(web() ? orthanc->httpPort() : orthanc->dicomPort(), kPassBytes, TroubleProxy::After::Trickle);
  const std::string out = pacstest::scratchFolder("hostile-rate-" + GetParam());
  const ProcessResult r = getThrough(proxy, {"--timeout", "3", "--deadline", "0", "--min-rate", "1"}, out);
  expectEndedCleanly(r, "below the minimum transfer rate of 1 KB/s", 12, out);
}

TEST_P(HostileServer, AConnectionCutMidRetrieveIsLostNotRefused) {
  TroubleProxy proxy(web() ? orthanc->httpPort() : orthanc->dicomPort(), kPassBytes, TroubleProxy::After::Cut);
  const std::string out = pacstest::scratchFolder("hostile-cut-" + GetParam());
  const ProcessResult r = getThrough(proxy, {"--timeout", "5"}, out);
  // DCMTK sees the cut while sending or while reading, by timing.
  expectEndedCleanly(r, web() ? "ended early" : "was lost after|or the connection broke) during the retrieve (after", 10, out);
}

TEST(HostileServerMessages, DcmtkLineBreaksDoNotReachTheTerminal) {
  // Nobody listens: DCMTK's condition text for this has several lines.
  const std::string servers = pacstest::scratchFolder("hostile-nobody") + "/servers.json";
  std::ofstream(servers) << "{\"servers\": [{\"name\": \"dimse\", \"dimse\": {\"host\": \"127.0.0.1\", \"port\": "
                         << pacstest::freePort() << ", \"called-aet\": \"PACS\", \"calling-aet\": \"SIGHTLINE\"}}]}";
  const ProcessResult r = testsupport::runCli({"pacs", "echo", "--servers", servers, "--server", "dimse", "--timeout", "3"});
  EXPECT_NE(r.exitCode, 0);
  const auto errors = testsupport::linesStartingWith(r.err, "error: ");
  ASSERT_EQ(errors.size(), 1u) << r.err;
  EXPECT_EQ(errors[0].find("\\x0a"), std::string::npos) << errors[0];
}

INSTANTIATE_TEST_SUITE_P(Protocols, HostileServer, ::testing::Values("web", "dimse"));

}  // namespace
