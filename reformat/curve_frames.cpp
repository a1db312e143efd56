#include "reformat/curve_frames.h"

#include <cmath>
#include <stdexcept>

namespace reformat {

using core::cross;
using core::dot;
using core::norm;
using core::normalized;

Vec3 rotateAbout(Vec3 v, Vec3 axis, double angleDeg) {
  const double a = angleDeg * std::acos(-1.0) / 180.0, c = std::cos(a), s = std::sin(a);
  const Vec3 k = normalized(axis);
  return c * v + s * cross(k, v) + ((1 - c) * dot(k, v)) * k;
}

std::vector<CurveFrame> curveFrames(const picking::Polyline& curve, double spacingMm, double rotationDeg) {
  if (!(spacingMm > 0) || !std::isfinite(spacingMm)) throw std::invalid_argument("the spacing must be positive");
  if (!std::isfinite(rotationDeg)) throw std::invalid_argument("the rotation must be a finite angle");
  for (const Vec3& p : curve)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("the curve has a non-finite coordinate");
  // Repeated points carry no direction.
  picking::Polyline distinct;
  for (const Vec3& p : curve)
    if (distinct.empty() || norm(p - distinct.back()) > 1e-9) distinct.push_back(p);
  if (distinct.size() < 2) throw std::invalid_argument("the curve needs at least two distinct points");

  const std::vector<double> cumulative = picking::arcLengths(distinct);
  const double length = cumulative.back();
  const int n = static_cast<int>(std::floor(length / spacingMm + 1e-9));
  std::vector<double> at;
  for (int k = 0; k <= n; ++k) at.push_back(k * spacingMm);
  if (length - at.back() > 1e-6 * spacingMm) at.push_back(length);

  std::vector<CurveFrame> frames(at.size());
  for (size_t k = 0; k < at.size(); ++k) {
    frames[k].arcLengthMm = at[k];
    frames[k].pointLps = picking::pointAtArcLength(distinct, cumulative, at[k]);
    frames[k].tangent = picking::tangentAtArcLength(distinct, cumulative, at[k]);
  }
  // The first normal: anterior (or left) made perpendicular to the tangent.
  const Vec3 t0 = frames[0].tangent;
  Vec3 reference{0, -1, 0};
  if (std::abs(dot(reference, t0)) > 0.9) reference = {1, 0, 0};
  Vec3 r = normalized(reference - dot(reference, t0) * t0);
  frames[0].normal = rotateAbout(r, t0, rotationDeg);
  for (size_t k = 0; k + 1 < frames.size(); ++k) {
    // Double reflection: reflect across the plane bisecting the two points, then across
    // the one that brings the reflected tangent onto the next tangent.
    const Vec3 v1 = frames[k + 1].pointLps - frames[k].pointLps;
    const double c1 = dot(v1, v1);
    const Vec3 rL = frames[k].normal - ((2 / c1) * dot(v1, frames[k].normal)) * v1;
    const Vec3 tL = frames[k].tangent - ((2 / c1) * dot(v1, frames[k].tangent)) * v1;
    const Vec3 v2 = frames[k + 1].tangent - tL;
    const double c2 = dot(v2, v2);
    Vec3 next = c2 > 1e-20 ? rL - ((2 / c2) * dot(v2, rL)) * v2 : rL;
    const Vec3 t = frames[k + 1].tangent;
    next = normalized(next - dot(next, t) * t);  // keep it exactly perpendicular
    frames[k + 1].normal = next;
  }
  for (CurveFrame& f : frames) f.binormal = cross(f.tangent, f.normal);
  return frames;
}

}  // namespace reformat
