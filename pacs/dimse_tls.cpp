#include "pacs/dimse_tls.h"

#include <dcmtk/config/osconfig.h>  // must come first
#include <dcmtk/dcmtls/tlslayer.h>

#include <unistd.h>

#include <stdexcept>

#include "pacs/dcmtk_setup.h"

namespace pacs {

namespace {

void check(const OFCondition& c, const std::string& server, const std::string& what) {
  if (c.bad()) throw std::runtime_error("server '" + server + "': " + what + ": " + oneLine(c.text()));
}

// DCMTK's own message for an unreadable file is generic; say which file.
const std::string& readable(const std::string& file, const std::string& server, const char* key) {
  if (::access(file.c_str(), R_OK) != 0) {
    throw std::runtime_error("server '" + server + "': cannot read the TLS \"" + key + "\" file '" + file + "'");
  }
  return file;
}

}  // namespace

std::unique_ptr<DcmTLSTransportLayer> makeTlsLayer(const std::string& serverName, const DimseTls& tls) {
  // No random seed file: OpenSSL seeds itself from the operating system.
  auto layer = std::make_unique<DcmTLSTransportLayer>(NET_REQUESTOR, nullptr, OFTrue);
  if (!*layer) throw std::runtime_error("server '" + serverName + "': the TLS layer could not be set up (OpenSSL)");
  check(layer->setTLSProfile(TSP_Profile_BCP195), serverName, "TLS profile");
  check(layer->activateCipherSuites(), serverName, "TLS cipher suites");
  if (!tls.ca.empty()) {
    check(layer->addTrustedCertificateFile(readable(tls.ca, serverName, "ca").c_str(), DCF_Filetype_PEM), serverName,
          "TLS \"ca\" file '" + tls.ca + "'");
  }
  if (!tls.cert.empty()) {
    check(layer->setPrivateKeyFile(readable(tls.key, serverName, "key").c_str(), DCF_Filetype_PEM), serverName,
          "TLS \"key\" file '" + tls.key + "'");
    check(layer->setCertificateFile(readable(tls.cert, serverName, "cert").c_str(), DCF_Filetype_PEM), serverName,
          "TLS \"cert\" file '" + tls.cert + "'");
    if (!layer->checkPrivateKeyMatchesCertificate()) {
      throw std::runtime_error("server '" + serverName + "': the TLS \"key\" '" + tls.key + "' does not belong to \"cert\" '" +
                               tls.cert + "'");
    }
  }
  layer->setCertificateVerification(tls.verify ? DCV_requireCertificate : DCV_ignoreCertificate);
  return layer;
}

}  // namespace pacs
