#include "render/slice_plane.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace render {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Vec3 SlicePlane::pixelToLps(double col, double row) const {
  return centreLps + ((col - 0.5 * (width - 1)) * pixelMm) * rightLps -
         ((row - 0.5 * (height - 1)) * pixelMm) * upLps;
}

void SlicePlane::lpsToPixel(const Vec3& lps, double& col, double& row) const {
  const Vec3 d = lps - centreLps;
  col = dot(d, rightLps) / pixelMm + 0.5 * (width - 1);
  row = 0.5 * (height - 1) - dot(d, upLps) / pixelMm;
}

Vec3 defaultUp(const Vec3& n) {
  int nearest = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(n[a]) > std::abs(n[nearest])) nearest = a;
  return nearest == 2 ? Vec3{0, -1, 0} : Vec3{0, 0, 1};
}

SlicePlane makeSlicePlane(const Vec3& pointLps, const Vec3& normalLps, const std::optional<Vec3>& upLps,
                          int width, int height, double pixelMm) {
  if (!finite(pointLps)) throw std::invalid_argument("the point must be finite");
  if (!finite(normalLps) || !(norm(normalLps) > 1e-12)) throw std::invalid_argument("the normal must not be zero");
  if (width < 1 || height < 1 || width > kMaxSlicePixels || height > kMaxSlicePixels)
    throw std::invalid_argument("the size must be 1.." + std::to_string(kMaxSlicePixels) + " pixels a side");
  if (!std::isfinite(pixelMm) || !(pixelMm > 0)) throw std::invalid_argument("the pixel size must be positive");
  const Vec3 n = normalized(normalLps);
  Vec3 up = upLps ? *upLps : defaultUp(n);
  if (!finite(up) || !(norm(up) > 1e-12)) throw std::invalid_argument("the up vector must not be zero");
  up = normalized(up);
  // Within 1 degree of the normal, up's projection is too short to say which way is up.
  if (norm(cross(n, up)) < std::sin(M_PI / 180)) throw std::invalid_argument("the up vector is parallel to the normal");
  const Vec3 inPlaneUp = normalized(up - dot(up, n) * n);
  SlicePlane p;
  p.centreLps = pointLps;
  p.normalLps = n;
  p.upLps = inPlaneUp;
  p.rightLps = normalized(cross(n, inPlaneUp));
  p.pixelMm = pixelMm;
  p.width = width;
  p.height = height;
  return p;
}

SlicePlane movedAlongNormal(const SlicePlane& plane, double distanceMm) {
  SlicePlane p = plane;
  p.centreLps = plane.centreLps + distanceMm * plane.normalLps;
  return p;
}

}  // namespace render
