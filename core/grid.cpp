#include "core/grid.h"

#include <algorithm>
#include <limits>

namespace core {

Vec3 Grid::lpsToIndex(const Vec3& lps) const {
  Mat3 inv;
  if (!inverse(direction, inv)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  const Vec3 mm = mul(inv, lps - originLps);
  return {mm.x / spacingMm.x, mm.y / spacingMm.y, mm.z / spacingMm.z};
}

Mat4 Grid::indexToLpsMatrix() const {
  Mat4 m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[4 * r + c] = direction[3 * r + c] * spacingMm[c];
    m[4 * r + 3] = originLps[r];
  }
  m[15] = 1;
  return m;
}

std::array<Vec3, 8> Grid::cornersLps() const {
  std::array<Vec3, 8> corners;
  for (int c = 0; c < 8; ++c) {
    const Vec3 ijk{(c & 1) ? dims[0] - 1.0 : 0.0, (c & 2) ? dims[1] - 1.0 : 0.0, (c & 4) ? dims[2] - 1.0 : 0.0};
    corners[static_cast<size_t>(c)] = indexToLps(ijk);
  }
  return corners;
}

std::array<double, 6> Grid::boundsLps() const {
  std::array<double, 6> b{};
  for (int a = 0; a < 3; ++a) {
    b[2 * a] = std::numeric_limits<double>::max();
    b[2 * a + 1] = std::numeric_limits<double>::lowest();
  }
  for (const Vec3& p : cornersLps()) {
    for (int a = 0; a < 3; ++a) {
      b[2 * a] = std::min(b[2 * a], p[a]);
      b[2 * a + 1] = std::max(b[2 * a + 1], p[a]);
    }
  }
  return b;
}

}  // namespace core
