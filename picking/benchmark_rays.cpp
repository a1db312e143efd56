#include "picking/benchmark_rays.h"

#include <cmath>
#include <random>

namespace picking {

std::vector<Ray> randomRaysThroughVolume(const VolumeView& v, int count, RayDirections directions, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss;
  const core::Grid& g = v.grid;
  auto world = [&](Vec3 idx) { return g.indexToLps(idx); };
  const double diagonalMm = norm(world({double(g.dims[0] - 1), double(g.dims[1] - 1), double(g.dims[2] - 1)}) -
                                 world({0, 0, 0}));
  std::vector<Ray> rays;
  rays.reserve(count);
  for (int i = 0; i < count; ++i) {
    Vec3 idx;
    for (int a = 0; a < 3; ++a) idx[a] = (0.25 + 0.5 * unit(rng)) * (g.dims[a] - 1);
    const Vec3 through = world(idx);
    Vec3 d;
    if (directions == RayDirections::AxisAligned) {
      const Vec3 axis = core::column(g.direction, i % 3);
      d = (i / 3) % 2 ? axis : -1.0 * axis;
    } else {
      d = normalized(Vec3{gauss(rng), gauss(rng), gauss(rng)});
    }
    rays.push_back({through - (diagonalMm + 1.0) * d, d});
  }
  return rays;
}

}  // namespace picking
