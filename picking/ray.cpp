#include "picking/ray.h"

namespace picking {
Ray rayThroughPixel(const Camera& camera, int, int, double, double) {
  return {camera.positionLps, camera.focalPointLps - camera.positionLps};
}
}  // namespace picking
