#include "pacs/client.h"

#include "pacs/dicomweb_client.h"
#include "pacs/dimse_client.h"

namespace pacs {

std::unique_ptr<Client> makeClient(const Server& server, const std::string& password, const ClientOptions& options) {
  if (server.dimse) return std::make_unique<DimseClient>(server, options);
  return std::make_unique<DicomWebClient>(server, password, options);
}

}  // namespace pacs
