// The DICOM TLS layer (PS3.15 B.1, DCMTK's dcmtls over OpenSSL) for a DIMSE association,
// from a servers file's "tls" object: TLS 1.2 or later with BCP 195 cipher suites, the
// server's certificate checked against "ca", the client's own certificate when given.
#pragma once
#include <memory>
#include <string>

#include "pacs/servers_file.h"

class DcmTLSTransportLayer;

namespace pacs {

// Throws std::runtime_error naming the server and the file when a certificate or key
// cannot be read, or the key does not match the certificate.
std::unique_ptr<DcmTLSTransportLayer> makeTlsLayer(const std::string& serverName, const DimseTls& tls);

}  // namespace pacs
