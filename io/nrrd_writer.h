// Writing a float image with its LPS geometry as NRRD (one file, raw data attached), for
// `sightline-cli reslice`. Standard library only.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace io {

struct NrrdImage {
  std::array<int, 3> sizes{1, 1, 1};             // samples per axis, the first fastest
  std::array<double, 3> originLps{0, 0, 0};       // centre of sample (0, 0, 0)
  std::array<std::array<double, 3>, 3> axesLps{};  // LPS step (mm) per axis: `space directions`
  std::vector<float> values;                       // sizes[0] * sizes[1] * sizes[2]
  std::vector<std::string> comments;               // "# ..." lines (no newlines)
};

// Writes `space: left-posterior-superior`, `space origin` and `space directions` exactly
// (17 significant digits). The file appears complete or not at all (written beside it,
// then renamed). Throws std::runtime_error naming the path.
void writeNrrd(const std::string& path, const NrrdImage& image);

}  // namespace io
