#include "render/mpr_geometry.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace render {
namespace {

using picking::Mat3;
using picking::Vec3;

// General 3x3 inverse (the direction may be sheared, so no transpose shortcut).
Mat3 inverse(const Mat3& m) {
  const double c00 = m[4] * m[8] - m[5] * m[7];
  const double c01 = m[5] * m[6] - m[3] * m[8];
  const double c02 = m[3] * m[7] - m[4] * m[6];
  const double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  const double s = det != 0 ? 1.0 / det : 0.0;
  return {c00 * s, (m[2] * m[7] - m[1] * m[8]) * s, (m[1] * m[5] - m[2] * m[4]) * s,
          c01 * s, (m[0] * m[8] - m[2] * m[6]) * s, (m[2] * m[3] - m[0] * m[5]) * s,
          c02 * s, (m[1] * m[6] - m[0] * m[7]) * s, (m[0] * m[4] - m[1] * m[3]) * s};
}

// Index-space change per mm along a unit LPS direction.
Vec3 indexPerMm(const VoxelGrid& grid, const Vec3& unitLps) {
  Vec3 g = mul(inverse(grid.direction), unitLps);
  for (int a = 0; a < 3; ++a) g[a] /= grid.spacingMm[a];
  return g;
}

}  // namespace

PlaneAxes planeAxes(PatientPlane plane) {
  switch (plane) {
    case PatientPlane::Axial:
      return {{1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    case PatientPlane::Coronal:
      return {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
    case PatientPlane::Sagittal:
      return {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
  }
  return {};
}

Vec3 sliceScrollDirection(PatientPlane plane) {
  switch (plane) {
    case PatientPlane::Axial:
      return {0, 0, 1};
    case PatientPlane::Coronal:
      return {0, -1, 0};
    case PatientPlane::Sagittal:
      return {1, 0, 0};
  }
  return {};
}

const char* planeName(PatientPlane plane) {
  switch (plane) {
    case PatientPlane::Axial:
      return "Axial";
    case PatientPlane::Coronal:
      return "Coronal";
    case PatientPlane::Sagittal:
      return "Sagittal";
  }
  return "";
}

std::string orientationLetters(const Vec3& directionLps) {
  const double length = norm(directionLps);
  if (length <= 0) return "";
  constexpr double kMinComponent = 0.17364817766693033;  // sin(10 deg)
  static const char kPositive[3] = {'L', 'P', 'S'};
  static const char kNegative[3] = {'R', 'A', 'I'};
  std::vector<std::pair<double, char>> parts;
  for (int a = 0; a < 3; ++a) {
    const double c = directionLps[a] / length;
    if (std::abs(c) >= kMinComponent) parts.push_back({std::abs(c), c > 0 ? kPositive[a] : kNegative[a]});
  }
  std::stable_sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string letters;
  for (const auto& part : parts) letters += part.second;
  return letters;
}

Vec3 indexToLps(const VoxelGrid& grid, const Vec3& ijk) {
  const Vec3 mm{ijk.x * grid.spacingMm.x, ijk.y * grid.spacingMm.y, ijk.z * grid.spacingMm.z};
  return grid.originLps + mul(grid.direction, mm);
}

Vec3 lpsToIndex(const VoxelGrid& grid, const Vec3& lps) {
  Vec3 ijk = mul(inverse(grid.direction), lps - grid.originLps);
  for (int a = 0; a < 3; ++a) ijk[a] /= grid.spacingMm[a];
  return ijk;
}

double sliceStepMm(const VoxelGrid& grid, const Vec3& unitNormalLps) {
  const Vec3 g = indexPerMm(grid, unitNormalLps);
  const double fastest = std::max({std::abs(g.x), std::abs(g.y), std::abs(g.z)});
  return fastest > 0 ? 1.0 / fastest : 1.0;
}

int sliceAxis(const VoxelGrid& grid, const Vec3& unitNormalLps) {
  const Vec3 g = indexPerMm(grid, unitNormalLps);
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(g[a]) > std::abs(g[axis])) axis = a;
  return axis;
}

std::array<Vec3, 8> cornersLps(const VoxelGrid& grid) {
  std::array<Vec3, 8> corners;
  for (int c = 0; c < 8; ++c) {
    const Vec3 ijk{(c & 1) ? grid.dims[0] - 1.0 : 0.0, (c & 2) ? grid.dims[1] - 1.0 : 0.0,
                   (c & 4) ? grid.dims[2] - 1.0 : 0.0};
    corners[static_cast<size_t>(c)] = indexToLps(grid, ijk);
  }
  return corners;
}

}  // namespace render
