#include "picking/recentre.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "picking/value_sampler.h"

namespace picking {
namespace {

template <class T>
struct OpacityProbe {
  const Scene& scene;
  const IndexFrame& frame;
  ValueSampler<T> values;
  double operator()(Vec3 pLps) const {
    const Vec3 x = worldToIndex(frame, pLps);
    for (int a = 0; a < 3; ++a)
      if (!(x[a] >= -0.5 && x[a] <= values.dims()[a] - 0.5)) return 0.0;  // outside the volume
    const double v = values.at(scene.interpolation, x.x, x.y, x.z);
    return std::isfinite(v) ? scene.tf.scalarOpacity(v) : 0.0;  // TF in values
  }
};

// Two unit vectors spanning the plane perpendicular to t.
void planeAxes(Vec3 t, Vec3& u, Vec3& v) {
  const Vec3 helper = std::abs(t.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  u = normalized(cross(t, helper));
  v = cross(t, u);
}

template <class T>
Vec3 recentreWith(const OpacityProbe<T>& opacity, double stepMm, Vec3 p, Vec3 tangent, const RecentreOptions& o) {
  const Vec3 t = normalized(tangent);
  if (!(norm(t) > 0)) return p;
  Vec3 u, v;
  planeAxes(t, u, v);
  const Vec3 start = p;
  const int pairs = std::max(2, o.directions / 2);
  for (int it = 0; it < o.iterations; ++it) {
    const double level = 0.5 * opacity(p);
    if (!(level > 0)) return start;
    // Distance to the boundary along d: the first step where opacity drops below level,
    // interpolated between the last step above and it.
    auto boundary = [&](Vec3 d, double& r) {
      double prevR = 0, prevA = 2 * level;
      for (double s = stepMm; s <= o.maxRadiusMm; s += stepMm) {
        const double a = opacity(p + s * d);
        if (a < level) {
          r = prevR + (prevA - level) / (prevA - a) * (s - prevR);
          return true;
        }
        prevR = s;
        prevA = a;
      }
      return false;
    };
    Vec3 offset;
    for (int k = 0; k < pairs; ++k) {
      const double angle = std::acos(-1.0) * k / pairs;
      const Vec3 d = std::cos(angle) * u + std::sin(angle) * v;
      double rPlus = 0, rMinus = 0;
      if (!boundary(d, rPlus) || !boundary(-1.0 * d, rMinus)) return start;
      offset = offset + (0.5 * (rPlus - rMinus)) * d;  // the chord's midpoint
    }
    p = p + (2.0 / pairs) * offset;
    if (norm(p - start) > o.maxRadiusMm) return start;
  }
  return p;
}

}  // namespace

Vec3 recentre(const Scene& scene, const IndexFrame& frame, Vec3 pointLps, Vec3 tangent, const RecentreOptions& o) {
  const Vec3& sp = scene.volume.grid.spacingMm;
  const double stepMm = 0.25 * std::min({sp.x, sp.y, sp.z});
  if (scene.volume.type == VoxelType::Int16)
    return recentreWith(OpacityProbe<int16_t>{scene, frame, ValueSampler<int16_t>(scene.volume)}, stepMm, pointLps,
                        tangent, o);
  return recentreWith(OpacityProbe<float>{scene, frame, ValueSampler<float>(scene.volume)}, stepMm, pointLps, tangent,
                      o);
}

}  // namespace picking
