// libFuzzer: a WADO-RS answer as the DICOMweb client reads it. Input: a Content-Type line,
// "\n", then the body, fed to pacs::MultipartParser in chunks whose size the first byte
// picks; each part goes through the SOP Instance UID reader, as the client does.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pacs/dicom_meta.h"
#include "pacs/multipart.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const size_t chunk = 1 + data[0] % 64;
  const std::string input(reinterpret_cast<const char*>(data + 1), size - 1);
  const size_t eol = input.find('\n');
  if (eol == std::string::npos) return 0;
  const std::string boundary = pacs::multipartBoundary(input.substr(0, eol));
  try {
    pacs::MultipartParser parser(boundary, [](const std::string&, std::string&& part) {
      (void)pacs::mediaStorageSopInstanceUid(part);
    });
    for (size_t at = eol + 1; at < input.size(); at += chunk) {
      parser.feed(input.data() + at, std::min(chunk, input.size() - at));
    }
    parser.finish();
  } catch (const pacs::MalformedMultipart&) {
    // the expected outcome for most inputs
  }
  return 0;
}
