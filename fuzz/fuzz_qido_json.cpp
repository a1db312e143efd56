// libFuzzer: a QIDO-RS answer read as studies and as series.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pacs/qido_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string json(reinterpret_cast<const char*>(data), size);
  try {
    (void)pacs::readQidoStudies(json);
  } catch (const pacs::MalformedQidoJson&) {
  }
  try {
    (void)pacs::readQidoSeries(json);
  } catch (const pacs::MalformedQidoJson&) {
  }
  return 0;
}
