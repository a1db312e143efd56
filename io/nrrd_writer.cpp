#include "io/nrrd_writer.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "core/atomic_file.h"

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

std::string header(const std::string& path, const NrrdImage& image) {
  const int n = image.dimension;
  auto perAxis = [n](auto text) {
    std::string line;
    for (int a = 0; a < n; ++a) line += (a ? " " : "") + text(a);
    return line + "\n";
  };
  std::string h = "NRRD0004\n";
  for (const std::string& c : image.comments) {
    if (c.find('\n') != std::string::npos) throw std::runtime_error(path + ": a NRRD comment may not hold a newline");
    h += "# " + c + "\n";
  }
  h += std::string("type: ") + (image.labels.empty() ? "float" : "uchar") + "\ndimension: " + std::to_string(n) + "\n";
  if (image.lps) h += "space: left-posterior-superior\n";
  h += "sizes: " + perAxis([&](int a) { return std::to_string(image.sizes[a]); });
  if (image.lps) {
    h += "space directions: " + perAxis([&](int a) { return vector(image.axesLps[a]); });
    h += "kinds: " + perAxis([](int) { return std::string("domain"); });
  } else {
    h += "spacings: " + perAxis([&](int a) { return number(image.spacingsMm[a]); });
    h += "units: " + perAxis([](int) { return std::string("\"mm\""); });
    h += "kinds: " + perAxis([](int) { return std::string("space"); });
  }
  h += std::string("endian: ") + (littleEndianHost() ? "little" : "big") + "\nencoding: raw\n";
  if (image.lps) h += "space origin: " + vector(image.originLps) + "\n";
  for (const auto& [key, value] : image.keyValues) {
    if (key.find_first_of(":\n") != std::string::npos || value.find('\n') != std::string::npos)
      throw std::runtime_error(path + ": a NRRD key/value may not hold a newline or a colon in its key");
    h += key + ":=" + value + "\n";
  }
  return h + "\n";
}

}  // namespace

void writeNrrd(const std::string& path, const NrrdImage& image) {
  if (image.dimension != 2 && image.dimension != 3) throw std::runtime_error(path + ": NRRD of 2 or 3 axes only");
  if (image.dimension == 2 && image.sizes[2] != 1) throw std::runtime_error(path + ": a plane image of several slices");
  const size_t count = static_cast<size_t>(image.sizes[0]) * image.sizes[1] * image.sizes[2];
  const bool labels = !image.labels.empty();
  if (image.sizes[0] < 1 || image.sizes[1] < 1 || image.sizes[2] < 1 ||
      (labels ? image.labels.size() != count || !image.values.empty() : image.values.size() != count))
    throw std::runtime_error(path + ": the image is empty or of the wrong size");
  const std::string text = header(path, image);

  core::writeFileAtomically(path, [&](std::ostream& out) {
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (labels)
      out.write(reinterpret_cast<const char*>(image.labels.data()), static_cast<std::streamsize>(count));
    else
      out.write(reinterpret_cast<const char*>(image.values.data()), static_cast<std::streamsize>(count * sizeof(float)));
  });
}

}  // namespace io
