// libFuzzer: an HTTP/1.1 response as the plain-socket WADO-RS reader gets it from the
// network, fed to pacs::HttpResponseParser in reads whose size the first byte picks, the
// body on into the multipart parser when the head names a boundary, as the client does.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "pacs/http_response.h"
#include "pacs/multipart.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const size_t chunk = 1 + data[0] % 64;
  const std::string input(reinterpret_cast<const char*>(data + 1), size - 1);
  std::unique_ptr<pacs::MultipartParser> parts;
  try {
    pacs::HttpResponseParser* self = nullptr;
    pacs::HttpResponseParser parser([&](const char* body, size_t n) {
      if (!parts) parts = std::make_unique<pacs::MultipartParser>(pacs::multipartBoundary(self->head().contentType),
                                                                  [](const std::string&, std::string&&) {});
      parts->feed(body, n);
      return true;
    });
    self = &parser;
    for (size_t at = 0; at < input.size(); at += chunk) {
      if (!parser.feed(input.data() + at, std::min(chunk, input.size() - at)) || parser.complete()) break;
    }
    parser.finishAtClose();
  } catch (const pacs::MalformedHttp&) {
    // the expected outcome for most inputs
  } catch (const pacs::MalformedMultipart&) {
  }
  return 0;
}
