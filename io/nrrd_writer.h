// Writing a float image as NRRD (teem's format: a text header, then the raw samples), the one
// NRRD writer: `sightline-cli reslice` (3D, LPS geometry) and `sightline-cli cpr` (a
// straightened image with pixel spacings, no place in the patient). Standard library only;
// 3D Slicer, ITK and teem read what it writes.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace io {

struct NrrdImage {
  std::array<int, 3> sizes{1, 1, 1};  // samples per axis, the first fastest
  int dimension = 3;                  // 2: a plane image, sizes[2] is 1 and not written
  // With LPS geometry: `space: left-posterior-superior`, `space origin`, `space directions`.
  bool lps = true;
  std::array<double, 3> originLps{0, 0, 0};       // centre of sample (0, 0, 0)
  std::array<std::array<double, 3>, 3> axesLps{};  // LPS step (mm) per axis: `space directions`
  // Without (lps false): `spacings` in mm per axis.
  std::array<double, 3> spacingsMm{1, 1, 1};
  std::vector<float> values;                                   // sizes[0] * sizes[1] * sizes[2]
  // A label map instead (`type: uchar`, what 3D Slicer opens as a segmentation): used when
  // not empty, and then `values` stays empty.
  std::vector<uint8_t> labels;
  std::vector<std::string> comments;                           // "# ..." lines (no newlines)
  std::vector<std::pair<std::string, std::string>> keyValues;  // "key:=value" lines
};

// Writes the geometry exactly (17 significant digits). The file appears complete or not at
// all (written beside it, then renamed). Throws std::runtime_error naming the path for an
// empty or mis-sized image, a newline in a comment or key/value (or a colon in a key), or a
// file that cannot be written.
void writeNrrd(const std::string& path, const NrrdImage& image);

}  // namespace io
