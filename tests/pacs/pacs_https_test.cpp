// The DICOMweb client over HTTPS. Orthanc's own HTTPS crashes in Debian 12's build, so a
// TLS proxy (stunnel4) with a certificate made here (openssl) sits in front of its HTTP
// port. Checks: with the certificate trusted ("ca-certificates" in the servers file) a
// query and a retrieve work and the series loads voxel-identical; without it the client
// refuses the unverified server (one error line) instead of talking to it.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "tests/support/cli_run.h"

using pacstest::OrthancServer;
using testsupport::ProcessResult;

namespace {

const char kStunnel[] = "/usr/bin/stunnel4";
const char kOpenssl[] = "/usr/bin/openssl";

class TlsProxy {
 public:
  TlsProxy(const std::string& dir, int target) : port_(pacstest::freePort()) {
    cert_ = dir + "/cert.pem";
    const std::string key = dir + "/key.pem", config = dir + "/stunnel.conf";
    const ProcessResult r = testsupport::runProcess({kOpenssl, "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", key,
                                                     "-out", cert_, "-days", "2", "-subj", "/CN=127.0.0.1", "-addext",
                                                     "subjectAltName=IP:127.0.0.1"});
    if (r.exitCode != 0) throw std::runtime_error("openssl: " + r.err);
    std::ofstream(config) << "foreground = yes\npid =\n[dicomweb]\naccept = 127.0.0.1:" << port_
                          << "\nconnect = 127.0.0.1:" << target << "\ncert = " << cert_ << "\nkey = " << key << "\n";
    pid_ = ::fork();
    if (pid_ == 0) {
      const std::string log = dir + "/stunnel.log";
      std::FILE* f = std::freopen(log.c_str(), "w", stderr);
      (void)f;
      ::execl(kStunnel, kStunnel, config.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    for (int i = 0; i < 100 && !listening(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ~TlsProxy() {
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
  }
  int port() const { return port_; }
  const std::string& certificate() const { return cert_; }

 private:
  bool listening() const {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(uint16_t(port_));
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(fd);
    return ok;
  }
  int port_;
  pid_t pid_ = -1;
  std::string cert_;
};

TEST(PacsHttps, DicomWebThroughATlsProxy) {
  if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
  for (const char* tool : {kStunnel, kOpenssl}) {
    if (::access(tool, X_OK) != 0) GTEST_SKIP() << tool << " is not installed (scripts/setup installs stunnel4)";
  }
  pacstest::ensureQtApplication();
  const auto series = pacstest::phantomSeries("https-source", {32, 32, 6}, {});
  OrthancServer server(pacstest::scratchFolder("orthanc-https"), pacstest::seededStorage("https", {series}));
  const std::string dir = pacstest::scratchFolder("https");
  TlsProxy proxy(dir, server.httpPort());
  ::setenv(OrthancServer::kPasswordEnv, OrthancServer::kPassword, 1);
  auto serversFile = [&](const std::string& name, bool trust) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << "{\"servers\": [{\"name\": \"tls\", \"dicomweb\": \"https://127.0.0.1:" << proxy.port()
                        << "/dicom-web\", \"user\": \"" << OrthancServer::kUser << "\", \"password-env\": \""
                        << OrthancServer::kPasswordEnv << "\""
                        << (trust ? ", \"ca-certificates\": \"" + proxy.certificate() + "\"" : std::string()) << "}]}";
    return path;
  };
  const std::string trusted = serversFile("trusted.json", true);
  const std::string out = pacstest::scratchFolder("https-get");
  ProcessResult r = testsupport::runCli({"pacs", "get", "--servers", trusted, "--server", "tls", "--series", series.seriesUid, "--out", out});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(pacstest::voxelIdentical(*pacstest::loadOnlySeries(out), *pacstest::loadOnlySeries(series.folder)));

  r = testsupport::runCli({"pacs", "studies", "--servers", serversFile("untrusted.json", false), "--server", "tls"});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(testsupport::linesStartingWith(r.err, "error: ").size(), 1u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
