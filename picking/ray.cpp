#include "picking/ray.h"

#include <cmath>

namespace picking {

// As vtkCamera with the vertical view angle: the image plane's half height at unit
// distance is tan(angle/2) (perspective) or the parallel scale (parallel), and the
// half width follows from the viewport's aspect ratio.
Ray rayThroughPixel(const Camera& camera, int widthPx, int heightPx, double xPx, double yPx) {
  const Vec3 forward = normalized(camera.focalPointLps - camera.positionLps);
  const Vec3 right = normalized(cross(forward, camera.viewUp));
  const Vec3 up = cross(right, forward);
  const double w = widthPx > 0 ? widthPx : 1;
  const double h = heightPx > 0 ? heightPx : 1;
  const double xNdc = 2.0 * xPx / w - 1.0;  // -1 left .. +1 right
  const double yNdc = 1.0 - 2.0 * yPx / h;  // +1 top .. -1 bottom (pixel y grows downwards)
  const double aspect = w / h;
  if (camera.parallel) {
    const double halfH = camera.parallelScaleMm;
    return {camera.positionLps + (xNdc * halfH * aspect) * right + (yNdc * halfH) * up, forward, camera.nearMm};
  }
  const double pi = std::acos(-1.0);
  const double halfH = std::tan(camera.viewAngleDeg * pi / 360.0);
  const Vec3 direction = forward + (xNdc * halfH * aspect) * right + (yNdc * halfH) * up;
  // The near plane is nearMm along forward; direction has a unit forward component.
  return {camera.positionLps, direction, camera.nearMm * norm(direction)};
}

}  // namespace picking
