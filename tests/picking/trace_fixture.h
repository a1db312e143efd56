// Strokes over phantoms with analytic centrelines, for the trace tests: parallel rays along
// the centreline's projection with a hand-like sideways jitter.
#pragma once
#include <cmath>
#include <vector>

#include "phantom/centreline.h"
#include "picking/ray.h"

namespace picking_test {

// About 1 mm of smooth sideways wobble (two slow sines and a faster one), as a hand
// following a line on screen: |jitter| <= 1.3 mm.
inline double handJitterMm(int i) {
  return 0.7 * std::sin(0.21 * i + 0.4) + 0.4 * std::sin(0.57 * i + 1.9) + 0.2 * std::sin(1.7 * i);
}

// n rays looking along viewDir through c(t) for t from ta to tb, each moved sideways (in
// the screen plane, across the stroke) by handJitterMm * jitterScale.
inline std::vector<picking::Ray> strokeAlong(const phantom::Centreline& c, picking::Vec3 viewDir, double ta, double tb,
                                             int n, double jitterScale = 1.0) {
  using picking::Vec3;
  const Vec3 d = core::normalized(viewDir);
  std::vector<picking::Ray> rays;
  for (int i = 0; i < n; ++i) {
    const double t = ta + (tb - ta) * i / (n - 1);
    const double h = 1e-4;
    Vec3 tangent = c.at(std::min(1.0, t + h)) - c.at(std::max(0.0, t - h));
    tangent = core::normalized(tangent - core::dot(tangent, d) * d);  // on screen
    const Vec3 across = core::normalized(core::cross(d, tangent));
    const Vec3 p = c.at(t) + (jitterScale * handJitterMm(i)) * across;
    rays.push_back({p - 300.0 * d, d});
  }
  return rays;
}

}  // namespace picking_test
