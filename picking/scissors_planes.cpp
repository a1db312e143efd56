#include "picking/scissors_planes.h"

#include <algorithm>
#include <cmath>

namespace picking {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The outline's corners: repeated points and points on a straight run between their
// neighbours dropped (a dragged outline has many; rounding leaves them a hair off the line).
std::vector<std::array<double, 2>> corners(const std::vector<std::array<double, 2>>& polygon) {
  double extent = 0;
  for (const auto& p : polygon) extent = std::max({extent, std::abs(p[0]), std::abs(p[1])});
  const double tiny = 1e-9 * (1 + extent);
  std::vector<std::array<double, 2>> points;
  for (const auto& p : polygon)
    if (points.empty() || std::hypot(p[0] - points.back()[0], p[1] - points.back()[1]) > tiny) points.push_back(p);
  while (points.size() > 1 && std::hypot(points[0][0] - points.back()[0], points[0][1] - points.back()[1]) <= tiny)
    points.pop_back();
  bool removed = true;
  while (removed && points.size() >= 3) {
    removed = false;
    for (size_t i = 0; i < points.size() && points.size() >= 3; ++i) {
      const auto& a = points[(i + points.size() - 1) % points.size()];
      const auto& b = points[i];
      const auto& c = points[(i + 1) % points.size()];
      const double e1u = b[0] - a[0], e1v = b[1] - a[1], e2u = c[0] - b[0], e2v = c[1] - b[1];
      const double crossZ = e1u * e2v - e1v * e2u, dotE = e1u * e2u + e1v * e2v;
      if (std::abs(crossZ) <= 1e-7 * std::hypot(e1u, e1v) * std::hypot(e2u, e2v) && dotE > 0) {
        points.erase(points.begin() + long(i));
        removed = true;
      }
    }
  }
  return points;
}

}  // namespace

std::optional<std::vector<ClipPlane>> keptByClipPlanes(const ScissorsCut& cut) {
  if (cut.cutInside) return std::nullopt;
  const std::vector<std::array<double, 2>> p = corners(cut.polygonMm);
  const size_t n = p.size();
  if (n < 3) return std::nullopt;
  // Convex and simple: every turn the same way, and the turns add up to one full turn.
  double turning = 0;
  int sign = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto &a = p[i], &b = p[(i + 1) % n], &c = p[(i + 2) % n];
    const double e1u = b[0] - a[0], e1v = b[1] - a[1], e2u = c[0] - b[0], e2v = c[1] - b[1];
    const double crossZ = e1u * e2v - e1v * e2u;
    const int s = crossZ > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return std::nullopt;
    sign = s;
    turning += std::atan2(crossZ, e1u * e2u + e1v * e2v);
  }
  if (std::abs(std::abs(turning) - 2 * kPi) > 1e-6) return std::nullopt;
  const auto lps = [&cut](const std::array<double, 2>& q) { return cut.originLps + q[0] * cut.uAxis + q[1] * cut.vAxis; };
  Vec3 centre{0, 0, 0};
  for (const auto& q : p) centre = centre + lps(q);
  centre = (1.0 / double(n)) * centre;
  const Vec3 w = cross(cut.uAxis, cut.vAxis);
  std::vector<ClipPlane> planes;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 a = lps(p[i]), b = lps(p[(i + 1) % n]);
    ClipPlane plane;
    if (cut.eyeLps) {
      plane.pointLps = *cut.eyeLps;
      plane.normal = normalized(cross(a - *cut.eyeLps, b - *cut.eyeLps));
    } else {
      plane.pointLps = a;
      plane.normal = normalized(cross(b - a, w));
    }
    if (dot(centre - plane.pointLps, plane.normal) < 0) plane.normal = -1.0 * plane.normal;  // keep the inside
    planes.push_back(plane);
  }
  return planes;
}

}  // namespace picking
