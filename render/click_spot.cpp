#include "render/click_spot.h"

#include <cmath>

namespace render {

bool sameCamera(const picking::Camera& a, const picking::Camera& b) {
  const double eps = 1e-6;
  return core::norm(a.positionLps - b.positionLps) < eps && core::norm(a.focalPointLps - b.focalPointLps) < eps &&
         core::norm(a.viewUp - b.viewUp) < eps && std::abs(a.viewAngleDeg - b.viewAngleDeg) < eps &&
         a.parallel == b.parallel && std::abs(a.parallelScaleMm - b.parallelScaleMm) < eps;
}

bool sameSpot(const ClickSpot& a, const ClickSpot& b) {
  return sameCamera(a.camera, b.camera) && std::hypot(a.xLogical - b.xLogical, a.yLogical - b.yLogical) <= kSameSpotPx;
}

}  // namespace render
