#include "fuzz/fuzz_input.h"
#include "io/series.h"

namespace fuzz {

void scanAndLoad(const std::string& path) {
  // Compressed pixel data may legitimately claim far more than the file holds, and io only
  // refuses volumes larger than physical memory; the RLIMIT_AS tests in tests/reliability
  // cover that refusal, so the fuzzer skips loading volumes above 64 MiB.
  constexpr double kMaxBytes = 64.0 * 1024 * 1024;
  try {
    for (const io::SeriesInfo& s : io::scanFolder(path)) {
      const auto& d = s.grid.dims;
      if (double(d[0]) * double(d[1]) * double(d[2]) * 4 > kMaxBytes) continue;
      try {
        io::loadSeries(s);
      } catch (const io::Error&) {
      }
    }
  } catch (const io::Error&) {
  }
}

}  // namespace fuzz
