// Tubes of known radius for the reformat tests, voxelized as float on oblique,
// anisotropic grids, with the scene view the reformat functions read.
#pragma once
#include <algorithm>
#include <cmath>

#include "phantom/centreline.h"
#include "phantom/voxelize.h"
#include "picking/polyline.h"
#include "picking/scene.h"

namespace reformat_test {

using picking::Vec3;

constexpr double kLumen = 300, kRadius = 3;

struct TubeVolume {
  phantom::Voxels voxels;
  picking::VolumeView view() const {
    picking::VolumeView v;
    v.voxels = voxels.floatVoxels.data();
    v.type = core::VoxelType::Float32;
    v.grid = voxels.grid;
    return v;
  }
  double finestMm() const {
    const Vec3& s = voxels.grid.spacingMm;
    return std::min({s.x, s.y, s.z});
  }
  double coarsestMm() const {
    const Vec3& s = voxels.grid.spacingMm;
    return std::max({s.x, s.y, s.z});
  }
};

// Rotation by angleDeg about a unit axis (Rodrigues).
inline core::Mat3 rotation(Vec3 axis, double angleDeg) {
  const Vec3 u = core::normalized(axis);
  const double a = angleDeg * std::acos(-1.0) / 180.0, c = std::cos(a), s = std::sin(a), t = 1 - c;
  return {t * u.x * u.x + c,       t * u.x * u.y - s * u.z, t * u.x * u.z + s * u.y,
          t * u.x * u.y + s * u.z, t * u.y * u.y + c,       t * u.y * u.z - s * u.x,
          t * u.x * u.z - s * u.y, t * u.y * u.z + s * u.x, t * u.z * u.z + c};
}

// A grid of spacing sp rotated by rot whose box holds the cube [-halfMm, halfMm]^3.
inline core::Grid obliqueGrid(double halfMm, Vec3 sp, core::Mat3 rot) {
  core::Grid g;
  g.spacingMm = sp;
  g.direction = rot;
  const double reach = halfMm * std::sqrt(3.0);
  for (int a = 0; a < 3; ++a) g.dims[a] = static_cast<int>(std::ceil(2 * reach / sp[a])) + 1;
  g.originLps = Vec3{} - core::mul(rot, {0.5 * (g.dims[0] - 1) * sp.x, 0.5 * (g.dims[1] - 1) * sp.y,
                                            0.5 * (g.dims[2] - 1) * sp.z});
  return g;
}

inline TubeVolume tubeVolume(const phantom::Phantom& p, const core::Grid& g) {
  phantom::VoxelizeOptions o;
  o.type = core::VoxelType::Float32;
  o.supersample = 3;  // partial-volume edges: the half-maximum level sits on the wall
  o.threads = 2;
  return {phantom::voxelize(p, g, o)};
}

inline picking::Polyline sampled(const phantom::Centreline& c, int n) {
  picking::Polyline line;
  for (int i = 0; i <= n; ++i) line.push_back(c.at(double(i) / n));
  return line;
}

// The lumen's edges in one image row at the half-maximum level, by linear interpolation
// outwards from the middle column; false when the middle is not inside the lumen.
inline bool rowLumen(const float* row, int width, double level, double& left, double& right) {
  const int mid = width / 2;
  if (!(row[mid] > level)) {
    // the lumen may be off centre: start at the row's brightest pixel
    return false;
  }
  int i = mid;
  while (i > 0 && row[i - 1] > level) --i;
  if (i == 0) return false;
  left = (i - 1) + (level - row[i - 1]) / (row[i] - row[i - 1]);
  int j = mid;
  while (j + 1 < width && row[j + 1] > level) ++j;
  if (j + 1 == width) return false;
  right = j + (row[j] - level) / (row[j] - row[j + 1]);
  return true;
}

// The shared helix: radius 12 mm, 30 mm per turn, 1.25 turns, a 3 mm tube around it, on a
// 0.6 x 0.7 x 1.0 mm grid rotated 25 degrees (voxelized once per test program).
inline const phantom::Centreline& helixAxis() {
  static const phantom::Centreline c = phantom::helix({0, 0, 0}, {0.3, -0.2, 1}, 12, 30, 1.25);
  return c;
}
inline const TubeVolume& helixTube() {
  static const TubeVolume v = [] {
    phantom::Phantom p;
    phantom::addTube(p, helixAxis(), kRadius, kLumen, "helix");
    return tubeVolume(p, obliqueGrid(24, {0.6, 0.7, 1.0}, rotation({1, 2, 3}, 25)));
  }();
  return v;
}

}  // namespace reformat_test
