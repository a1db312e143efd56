// A reformatted image: float values (NaN outside the volume), x fastest.
#pragma once
#include <cmath>
#include <vector>

namespace reformat {

struct Image {
  int width = 0, height = 0;
  double pixelXMm = 1, pixelYMm = 1;
  std::vector<float> values;
  float at(int x, int y) const { return values[static_cast<size_t>(y) * width + x]; }
};

}  // namespace reformat
