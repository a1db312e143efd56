// Blocking HTTP(S) requests over Qt Network for the DICOMweb client: Basic authentication in
// a header (never in the URL), a timeout on any wait for the next bytes, streaming of large
// answers, cancellation. Lives on one thread, which needs a QCoreApplication in the process.
#pragma once
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

class QNetworkAccessManager;

namespace pacs {

class TransferGuard;

struct HttpReply {
  int status = 0;
  std::string contentType;
  std::string body;  // empty when the body went to a streaming handler
  bool cancelled = false;
};

// A whole answer (a query's JSON, an error body) larger than this is refused, not cut: 32 MiB
// holds the attributes of well over 10,000 studies.
constexpr size_t kMaxAnswerBytes = size_t(32) << 20;

class HttpSession {
 public:
  // serverName appears in error messages; caCertificates ("" = system only) is a PEM file.
  HttpSession(std::string serverName, const std::string& user, const std::string& password, double timeoutS,
              const std::string& caCertificates);
  ~HttpSession();

  // Streams a 200 answer's body to onData (return false to cancel); any other status keeps
  // its body in the reply. A streamed GET of an http:// URL reads the socket directly
  // (plain_http.h); https:// and the other requests go through Qt Network. Throws std::runtime_error when the connection fails or times out.
  // A guard (a retrieve's deadline and minimum rate) sees every byte of the answer and ends
  // it with its TransferTooSlow.
  using DataHandler = std::function<bool(const HttpReply& head, const char* data, size_t size)>;
  HttpReply get(const std::string& url, const std::string& accept, const DataHandler& onData = {},
                TransferGuard* guard = nullptr);
  HttpReply post(const std::string& url, const std::string& contentType, const std::string& body,
                 const std::string& accept);

 private:
  HttpReply run(const std::string& method, const std::string& url, const std::string& accept,
                const std::string& contentType, const std::string* body, const DataHandler& onData,
                TransferGuard* guard);

  std::string serverName_;
  std::string authorization_;
  int timeoutMs_;
  std::unique_ptr<QNetworkAccessManager> net_;
  std::string caCertificates_;
};

}  // namespace pacs
