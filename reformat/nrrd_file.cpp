#include "reformat/nrrd_file.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace reformat {
namespace {

bool littleEndian() {
  const uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

std::string shortest(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

void writeNrrd(const std::string& path, const Image& image,
               const std::vector<std::pair<std::string, std::string>>& keyValues) {
  if (image.width < 1 || image.height < 1 || image.values.size() != size_t(image.width) * image.height)
    throw std::runtime_error(path + ": the image is empty");
  std::ostringstream header;
  header << "NRRD0004\n# Sightline curved reformation\n"
         << "type: float\ndimension: 2\nsizes: " << image.width << " " << image.height << "\n"
         << "spacings: " << shortest(image.pixelXMm) << " " << shortest(image.pixelYMm) << "\n"
         << "units: \"mm\" \"mm\"\nkinds: space space\nendian: little\nencoding: raw\n";
  for (const auto& [key, value] : keyValues) {
    if (key.find_first_of(":\n") != std::string::npos || value.find('\n') != std::string::npos)
      throw std::runtime_error(path + ": a NRRD key/value may not hold a newline or a colon in its key");
    header << key << ":=" << value << "\n";
  }
  header << "\n";
  const std::string tmp = path + ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
    const std::string h = header.str();
    out.write(h.data(), static_cast<std::streamsize>(h.size()));
    if (littleEndian()) {
      out.write(reinterpret_cast<const char*>(image.values.data()),
                static_cast<std::streamsize>(image.values.size() * sizeof(float)));
    } else {
      for (float v : image.values) {
        unsigned char b[4];
        std::memcpy(b, &v, 4);
        const unsigned char swapped[4] = {b[3], b[2], b[1], b[0]};
        out.write(reinterpret_cast<const char*>(swapped), 4);
      }
    }
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": writing failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write (" + why + ")");
  }
}

}  // namespace reformat
