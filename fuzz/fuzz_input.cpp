#include "fuzz/fuzz_input.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fuzz {

const std::string& scratchFolder() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    const std::string d = std::string(tmp && *tmp ? tmp : "/tmp") + "/sightline-fuzz-" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

void writeFile(const std::string& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
}

std::vector<std::string> splitFiles(const uint8_t* data, size_t size, size_t maxFiles) {
  std::vector<std::string> files;
  size_t at = 0;
  while (at + 4 <= size && files.size() < maxFiles) {
    const size_t n = size_t(data[at]) | size_t(data[at + 1]) << 8 | size_t(data[at + 2]) << 16 |
                     size_t(data[at + 3]) << 24;
    at += 4;
    const size_t take = std::min(n, size - at);
    files.emplace_back(reinterpret_cast<const char*>(data + at), take);
    at += take;
  }
  return files;
}

std::string joinFiles(const std::vector<std::string>& files) {
  std::string out;
  for (const std::string& f : files) {
    const size_t n = f.size();
    for (int b = 0; b < 4; ++b) out.push_back(char((n >> (8 * b)) & 0xff));
    out += f;
  }
  return out;
}

}  // namespace fuzz
