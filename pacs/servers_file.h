// The servers file: which PACS Sightline talks to and how (docs/pacs.md has the form).
//   {"servers": [
//     {"name": "web", "dicomweb": "http://host:8042/dicom-web", "user": "u", "password-env": "VAR"},
//     {"name": "dimse", "dimse": {"host": "h", "port": 4242, "called-aet": "PACS", "calling-aet": "SIGHTLINE"}},
//     {"name": "tls", "dimse": {"host": "h", "port": 2762, "called-aet": "PACS",
//                               "tls": {"ca": "ca.pem", "cert": "me.pem", "key": "me.key", "verify": true}}}
//   ]}
// It never holds a password: only the name of the environment variable that does.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace pacs {

// DICOM TLS (PS3.15 B.1) for a DIMSE server: the CA that signed the server's certificate,
// and the client's own certificate and key when the server asks for one. Paths are as
// written in the servers file, made absolute against the file's folder.
struct DimseTls {
  std::string ca;    // PEM; required when verify is true
  std::string cert;  // PEM client certificate ("" = none offered)
  std::string key;   // PEM private key of cert (unencrypted)
  bool verify = true;  // false: any server certificate is accepted (testing only)
};

struct DimseEndpoint {
  std::string host;
  int port = 104;
  std::string calledAet;
  std::string callingAet = "SIGHTLINE";
  std::optional<DimseTls> tls{};  // absent: plain TCP (the initializer keeps 4-field brace-init warning-free)
};

struct Server {
  std::string name;
  std::string dicomweb;        // base URL of the DICOMweb root ("" when DIMSE only)
  std::string user;            // HTTP Basic user ("" = no authentication)
  std::string passwordEnv;     // environment variable that holds the password ("" = prompt)
  std::string caCertificates;  // optional PEM file trusted for https (besides the system's)
  std::optional<DimseEndpoint> dimse;
};

// $XDG_CONFIG_HOME/sightline/servers.json, else ~/.config/sightline/servers.json.
std::string defaultServersPath();

// Throws std::runtime_error (one line, names the file) when it cannot be read or parsed,
// a server has no name, no protocol, or both, or a name repeats, or "dimse" or "tls" holds
// a key it does not know.
std::vector<Server> readServersFile(const std::string& path);

// Throws std::runtime_error naming the known servers when `name` is not among them.
const Server& findServer(const std::vector<Server>& servers, const std::string& name);

}  // namespace pacs
