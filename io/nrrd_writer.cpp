#include "io/nrrd_writer.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace io {
namespace {

std::string number(double v) {
  if (v == 0) v = 0;  // no "-0"
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string vector(const std::array<double, 3>& v) {
  return "(" + number(v[0]) + "," + number(v[1]) + "," + number(v[2]) + ")";
}

bool littleEndianHost() {
  const uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

}  // namespace

void writeNrrd(const std::string& path, const NrrdImage& image) {
  const size_t count = static_cast<size_t>(image.sizes[0]) * image.sizes[1] * image.sizes[2];
  if (image.values.size() != count) throw std::runtime_error("NRRD image of the wrong size for " + path);
  std::string header = "NRRD0004\n";
  for (const std::string& c : image.comments) header += "# " + c + "\n";
  header += "type: float\ndimension: 3\nspace: left-posterior-superior\n";
  header += "sizes: " + std::to_string(image.sizes[0]) + " " + std::to_string(image.sizes[1]) + " " +
            std::to_string(image.sizes[2]) + "\n";
  header += "space directions: " + vector(image.axesLps[0]) + " " + vector(image.axesLps[1]) + " " +
            vector(image.axesLps[2]) + "\n";
  header += "kinds: domain domain domain\n";
  header += std::string("endian: ") + (littleEndianHost() ? "little" : "big") + "\n";
  header += "encoding: raw\nspace origin: " + vector(image.originLps) + "\n\n";

  const std::filesystem::path target(path);
  const std::filesystem::path partial = target.string() + ".part";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    out.write(reinterpret_cast<const char*>(image.values.data()), static_cast<std::streamsize>(count * sizeof(float)));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw std::runtime_error("cannot write " + path);
    }
  }
  std::error_code ec;
  std::filesystem::rename(partial, target, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    throw std::runtime_error("cannot write " + path);
  }
}

}  // namespace io
