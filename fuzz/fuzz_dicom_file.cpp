// libFuzzer: arbitrary bytes as one DICOM file -> scanFolder -> loadSeries.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fuzz::scratchFolder() + "/input.dcm";
  fuzz::writeFile(path, data, size);
  fuzz::scanAndLoad(path);
  return 0;
}
