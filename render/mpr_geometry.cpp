#include "render/mpr_geometry.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace render {
namespace {

using core::Mat3;
using core::Vec3;

// Index-space change per mm along a unit LPS direction.
Vec3 indexPerMm(const core::Grid& grid, const Vec3& unitLps) {
  Mat3 inv{};  // stays zero for a singular direction: no axis changes fastest
  core::inverse(grid.direction, inv);
  Vec3 g = mul(inv, unitLps);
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

// Each plane has a colour; a crosshair line takes the colour of the plane it is the
// intersection with.
Rgb planeColour(PatientPlane plane) {
  switch (plane) {
    case PatientPlane::Axial:
      return {241, 90, 90};
    case PatientPlane::Coronal:
      return {110, 200, 110};
    case PatientPlane::Sagittal:
      return {237, 213, 90};
  }
  return {255, 255, 255};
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

double sliceStepMm(const core::Grid& grid, const Vec3& unitNormalLps) {
  const Vec3 g = indexPerMm(grid, unitNormalLps);
  const double fastest = std::max({std::abs(g.x), std::abs(g.y), std::abs(g.z)});
  return fastest > 0 ? 1.0 / fastest : 1.0;
}

int sliceAxis(const core::Grid& grid, const Vec3& unitNormalLps) {
  const Vec3 g = indexPerMm(grid, unitNormalLps);
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(g[a]) > std::abs(g[axis])) axis = a;
  return axis;
}

}  // namespace render
