// A real Orthanc for one test binary: its own temporary folder, free ports (found by
// binding port 0; a start that loses the race exits 255 and is retried), authentication
// on, RemoteAccessAllowed false, DicomCheckCalledAet true, the DICOMweb plugin loaded by
// its file. Never the system service, never ports 4242/8042. SIGTERM, then SIGKILL.
// Needs a QCoreApplication (the REST calls go through pacs::HttpSession).
#pragma once
#include <sys/types.h>

#include <string>
#include <vector>

namespace pacstest {

class OrthancServer {
 public:
  static constexpr const char* kAet = "TESTPACS";
  static constexpr const char* kCallingAet = "SIGHTLINE";
  static constexpr const char* kUser = "test";
  static constexpr const char* kPassword = "secret";
  static constexpr const char* kPasswordEnv = "SIGHTLINE_TEST_PACS_PASSWORD";

  // "" when Orthanc or its DICOMweb plugin is not installed (tests skip, saying so).
  static std::string missingReason();

  // seedStorage: a stopped server's storage folder (storageFolder()) to start from, so a
  // test gets uploaded images without uploading them again. extraConfig: more members of
  // the configuration object ("\"DicomTlsEnabled\": true, ..."), "" for none.
  explicit OrthancServer(const std::string& folder, const std::string& seedStorage = "", const std::string& extraConfig = "");
  ~OrthancServer();

  int httpPort() const { return httpPort_; }
  int dicomPort() const { return dicomPort_; }
  pid_t pid() const { return pid_; }
  std::string dicomWebUrl() const;
  std::string storageFolder() const { return folder_ + "/db"; }

  // POST /instances, one file at a time, over one kept-alive connection.
  void upload(const std::vector<std::string>& files);

  // A servers file with "web" (DICOMweb) and "dimse" entries for this server; `edit`
  // variants let tests break one thing (password variable, AE titles, port).
  struct Entries {
    std::string callingAet = kCallingAet, calledAet = kAet, passwordEnv = kPasswordEnv;
    int dicomPort = 0, httpPort = 0;  // 0: this server's
  };
  std::string writeServersFile(const std::string& path, const Entries& e) const;
  std::string writeServersFile(const std::string& path) const { return writeServersFile(path, Entries{}); }

  void stop();  // SIGTERM, SIGKILL after 10 s; idempotent

 private:
  bool startOnce();

  std::string folder_;
  std::string extraConfig_;
  int httpPort_ = 0, dicomPort_ = 0;
  pid_t pid_ = -1;
};

// A port nobody listens on at the moment (bound, then released).
int freePort();

}  // namespace pacstest
