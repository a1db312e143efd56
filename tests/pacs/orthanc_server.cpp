#include "tests/pacs/orthanc_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "pacs/http_session.h"

namespace fs = std::filesystem;

namespace pacstest {

namespace {
const char kPlugin[] = "/usr/share/orthanc/plugins/libOrthancDicomWeb.so";

std::string orthancBinary() {
  for (const char* p : {"/usr/sbin/Orthanc", "/usr/bin/Orthanc"}) {
    if (::access(p, X_OK) == 0) return p;
  }
  return {};
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    throw std::runtime_error("cannot bind a free port");
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

std::string OrthancServer::missingReason() {
  if (orthancBinary().empty()) return "Orthanc is not installed (scripts/setup installs the orthanc package)";
  if (::access(kPlugin, R_OK) != 0) return "Orthanc's DICOMweb plugin is not installed (package orthanc-dicomweb)";
  return {};
}

OrthancServer::OrthancServer(const std::string& folder, const std::string& seedStorage, const std::string& extraConfig)
    : folder_(folder), extraConfig_(extraConfig) {
  fs::remove_all(folder_);
  fs::create_directories(folder_);
  if (!seedStorage.empty()) fs::copy(seedStorage, storageFolder(), fs::copy_options::recursive);
  for (int attempt = 0; attempt < 5; ++attempt) {
    if (startOnce()) return;
  }
  throw std::runtime_error("Orthanc did not start; its log: " + fileText(folder_ + "/orthanc.log"));
}

OrthancServer::~OrthancServer() { stop(); }

std::string OrthancServer::dicomWebUrl() const { return "http://127.0.0.1:" + std::to_string(httpPort_) + "/dicom-web"; }

bool OrthancServer::startOnce() {
  httpPort_ = freePort();
  dicomPort_ = freePort();
  const std::string config = folder_ + "/orthanc.json", db = storageFolder();
  std::ofstream(config) << "{\"Name\": \"sightline-test\", \"StorageDirectory\": \"" << db << "\", \"IndexDirectory\": \""
                        << db << "\",\n \"HttpPort\": " << httpPort_ << ", \"DicomPort\": " << dicomPort_
                        << ", \"DicomAet\": \"" << kAet << "\", \"DicomCheckCalledAet\": true,\n"
                        << " \"RemoteAccessAllowed\": false, \"AuthenticationEnabled\": true,\n"
                        << " \"RegisteredUsers\": {\"" << kUser << "\": \"" << kPassword << "\"},\n"
                        << " \"DicomModalities\": {\"ws\": {\"AET\": \"" << kCallingAet
                        << "\", \"Host\": \"127.0.0.1\", \"Port\": " << freePort() << "}},\n"
                        << " \"Plugins\": [\"" << kPlugin << "\"],\n"
                        << " \"DicomWeb\": {\"Enable\": true, \"Root\": \"/dicom-web/\"},\n"
                        << (extraConfig_.empty() ? "" : " " + extraConfig_ + ",\n")
                        << " \"SaveJobs\": false, \"StableAge\": 1, \"HttpThreadsCount\": 4, \"DicomThreadsCount\": 2}\n";
  const std::string binary = orthancBinary(), log = folder_ + "/orthanc.log";
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::dup2(out, 1);
    ::dup2(out, 2);
    ::setenv("TCP_NODELAY", "1", 1);  // Nagle off on the server side too (docs/pacs.md)
    ::execl(binary.c_str(), binary.c_str(), config.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  pacs::HttpSession http("test-orthanc", kUser, kPassword, 2, "");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      if (WIFEXITED(status) && WEXITSTATUS(status) == 255) return false;  // a port was taken: new ports
      throw std::runtime_error("Orthanc exited at start; its log: " + fileText(log));
    }
    try {
      if (http.get("http://127.0.0.1:" + std::to_string(httpPort_) + "/system", "application/json").status == 200) return true;
    } catch (const std::exception&) {
      // not listening yet
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  stop();
  throw std::runtime_error("Orthanc did not answer within 30 s; its log: " + fileText(log));
}

void OrthancServer::upload(const std::vector<std::string>& files) {
  pacs::HttpSession http("test-orthanc", kUser, kPassword, 30, "");
  for (const std::string& f : files) {
    const auto r = http.post("http://127.0.0.1:" + std::to_string(httpPort_) + "/instances", "application/dicom",
                             fileText(f), "application/json");
    if (r.status != 200) throw std::runtime_error("Orthanc refused " + f + ": HTTP " + std::to_string(r.status) + " " + r.body);
  }
}

std::string OrthancServer::writeServersFile(const std::string& path, const Entries& e) const {
  std::ofstream(path) << "{\"servers\": [\n"
                      << "  {\"name\": \"web\", \"dicomweb\": \"http://127.0.0.1:" << (e.httpPort ? e.httpPort : httpPort_)
                      << "/dicom-web\", \"user\": \"" << kUser << "\", \"password-env\": \"" << e.passwordEnv << "\"},\n"
                      << "  {\"name\": \"dimse\", \"dimse\": {\"host\": \"127.0.0.1\", \"port\": "
                      << (e.dicomPort ? e.dicomPort : dicomPort_) << ", \"called-aet\": \"" << e.calledAet
                      << "\", \"calling-aet\": \"" << e.callingAet << "\"}}\n]}\n";
  return path;
}

void OrthancServer::stop() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGCONT);  // in case a test stopped it
  ::kill(pid_, SIGTERM);
  for (int i = 0; i < 200; ++i) {
    if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
      pid_ = -1;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

}  // namespace pacstest
