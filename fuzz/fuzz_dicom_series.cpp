// libFuzzer: a small set of files (see fuzz::splitFiles) in one folder -> scanFolder ->
// series grouping, slice layout -> loadSeries of each series.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  const std::string dir = fuzz::scratchFolder() + "/series";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<std::string> files = fuzz::splitFiles(data, size, 6);
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string& f = files[i];
    fuzz::writeFile(dir + "/IM" + std::to_string(i) + ".dcm", reinterpret_cast<const uint8_t*>(f.data()), f.size());
  }
  fuzz::scanAndLoad(dir);
  return 0;
}
