#include "pacs/http_session.h"

#include <QEventLoop>
#include <QNetworkAccessManager>
#include <QNetworkReply>
#include <QNetworkRequest>
#include <QSslCertificate>
#include <QSslConfiguration>
#include <QTimer>
#include <QUrl>

#include <exception>
#include <stdexcept>

#include "pacs/plain_http.h"
#include "pacs/transfer_guard.h"

namespace pacs {

HttpSession::HttpSession(std::string serverName, const std::string& user, const std::string& password, double timeoutS,
                         const std::string& caCertificates)
    : serverName_(std::move(serverName)),
      timeoutMs_(int(timeoutS * 1000)),
      net_(std::make_unique<QNetworkAccessManager>()),
      caCertificates_(caCertificates) {
  if (!user.empty()) {
    authorization_ = "Basic " + QByteArray::fromStdString(user + ":" + password).toBase64().toStdString();
  }
}

HttpSession::~HttpSession() = default;

HttpReply HttpSession::get(const std::string& url, const std::string& accept, const DataHandler& onData,
                           TransferGuard* guard) {
  return run("GET", url, accept, {}, nullptr, onData, guard);
}

HttpReply HttpSession::post(const std::string& url, const std::string& contentType, const std::string& body,
                            const std::string& accept) {
  return run("POST", url, accept, contentType, &body, {}, nullptr);
}

HttpReply HttpSession::run(const std::string& method, const std::string& url, const std::string& accept,
                           const std::string& contentType, const std::string* body, const DataHandler& onData,
                           TransferGuard* guard) {
  const QUrl qurl(QString::fromStdString(url), QUrl::StrictMode);
  if (!qurl.isValid() || (qurl.scheme() != "http" && qurl.scheme() != "https")) {
    throw std::runtime_error("server '" + serverName_ + "': not a valid http(s) URL");
  }
  if (method == "GET" && onData && qurl.scheme() == "http") {
    // A streamed retrieve over plain HTTP reads the socket directly (plain_http.h).
    PlainHttpRequest plain;
    plain.serverName = serverName_;
    plain.host = qurl.host().toStdString();
    plain.port = qurl.port(80);
    plain.target = qurl.path(QUrl::FullyEncoded).toStdString();
    if (plain.target.empty()) plain.target = "/";
    if (qurl.hasQuery()) plain.target += "?" + qurl.query(QUrl::FullyEncoded).toStdString();
    plain.headers = {{"Accept", accept}, {"Accept-Encoding", "identity"}};
    if (!authorization_.empty()) plain.headers.emplace_back("Authorization", authorization_);
    plain.timeoutMs = timeoutMs_;
    plain.guard = guard;
    return plainHttpGet(plain, onData);
  }
  QNetworkRequest request(qurl);
  request.setRawHeader("Accept", QByteArray::fromStdString(accept));
  // Qt asks for gzip by default, and Orthanc then compresses a WADO-RS series on the fly:
  // 17 s instead of 2 s for 300 CT images on localhost (docs/performance.md). Images hardly
  // compress; the answers come as they are.
  request.setRawHeader("Accept-Encoding", "identity");
  if (!authorization_.empty()) request.setRawHeader("Authorization", QByteArray::fromStdString(authorization_));
  if (!contentType.empty()) request.setHeader(QNetworkRequest::ContentTypeHeader, QByteArray::fromStdString(contentType));
  request.setTransferTimeout(timeoutMs_);  // restarts whenever bytes move
  request.setAttribute(QNetworkRequest::RedirectPolicyAttribute, QNetworkRequest::ManualRedirectPolicy);
  if (!caCertificates_.empty() && qurl.scheme() == "https") {
    QSslConfiguration ssl = QSslConfiguration::defaultConfiguration();
    const auto extra = QSslCertificate::fromPath(QString::fromStdString(caCertificates_));
    if (extra.isEmpty()) throw std::runtime_error("server '" + serverName_ + "': no certificate in its ca-certificates file");
    ssl.addCaCertificates(extra);
    request.setSslConfiguration(ssl);
  }

  QNetworkReply* reply = body ? net_->post(request, QByteArray::fromStdString(*body))
                              : net_->sendCustomRequest(request, QByteArray::fromStdString(method));
  // A streamed answer is held at most 4 MiB ahead of the handler: memory stays bounded for
  // any series, and a cancel or a failing server is noticed near where the data is.
  if (onData) reply->setReadBufferSize(4 << 20);
  HttpReply out;
  bool streaming = false, tooLarge = false;
  std::exception_ptr failure;
  QEventLoop loop;
  auto readHead = [&] {
    if (out.status) return;
    out.status = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
    out.contentType = reply->header(QNetworkRequest::ContentTypeHeader).toString().toStdString();
    streaming = onData && out.status == 200;
  };
  QObject::connect(reply, &QNetworkReply::metaDataChanged, &loop, readHead);
  QObject::connect(reply, &QNetworkReply::readyRead, &loop, [&] {
    readHead();
    const QByteArray chunk = reply->readAll();
    if (guard && !failure) {
      try {  // exceptions must not cross Qt's event loop: kept, rethrown below
        guard->add(uint64_t(chunk.size()));
      } catch (...) {
        failure = std::current_exception();
        reply->abort();
        return;
      }
    }
    if (!streaming) {
      if (tooLarge) return;
      if (out.body.size() + size_t(chunk.size()) > kMaxAnswerBytes) {
        tooLarge = true;  // a query answer this large is not an honest one: refused, not cut
        reply->abort();
        return;
      }
      out.body.append(chunk.constData(), size_t(chunk.size()));
      return;
    }
    if (out.cancelled || failure) return;
    try {  // exceptions must not cross Qt's event loop: kept, rethrown below
      if (!onData(out, chunk.constData(), size_t(chunk.size()))) out.cancelled = true;
    } catch (...) {
      failure = std::current_exception();
    }
    if (out.cancelled || failure) reply->abort();
  });
  QObject::connect(reply, &QNetworkReply::finished, &loop, &QEventLoop::quit);
  // The guard's bounds also while no byte comes (the transfer timeout restarts with each one).
  QTimer guardTimer;
  if (guard) {
    QObject::connect(&guardTimer, &QTimer::timeout, &loop, [&] {
      if (failure || out.cancelled) return;
      try {
        guard->check();
      } catch (...) {
        failure = std::current_exception();
        reply->abort();
      }
    });
    guardTimer.start(200);
  }
  if (!reply->isFinished()) loop.exec();
  guardTimer.stop();
  std::unique_ptr<QNetworkReply> owned(reply);
  readHead();
  if (failure) std::rethrow_exception(failure);
  if (tooLarge) {
    throw std::runtime_error("server '" + serverName_ + "' sent an answer larger than " +
                             std::to_string(kMaxAnswerBytes >> 20) + " MiB (refused)");
  }
  const QByteArray rest = reply->isOpen() ? reply->readAll() : QByteArray();
  if (!out.cancelled && !rest.isEmpty()) {
    if (streaming) {
      if (!onData(out, rest.constData(), size_t(rest.size()))) out.cancelled = true;
    } else if (out.body.size() + size_t(rest.size()) > kMaxAnswerBytes) {
      throw std::runtime_error("server '" + serverName_ + "' sent an answer larger than " +
                               std::to_string(kMaxAnswerBytes >> 20) + " MiB (refused)");
    } else {
      out.body.append(rest.constData(), size_t(rest.size()));
    }
  }
  if (out.cancelled) return out;
  const auto error = reply->error();
  if (error == QNetworkReply::OperationCanceledError) {
    throw std::runtime_error("server '" + serverName_ + "' did not answer within " + std::to_string(timeoutMs_ / 1000) + " s");
  }
  if (out.status == 401 || out.status == 403) {
    throw std::runtime_error("server '" + serverName_ + "' refused the credentials (HTTP " + std::to_string(out.status) + ")");
  }
  if (out.status == 0 || (error != QNetworkReply::NoError && out.status < 400)) {
    throw std::runtime_error("server '" + serverName_ + "': " + reply->errorString().toStdString());
  }
  return out;
}

}  // namespace pacs
