#include "render/plane_outline.h"

#include <algorithm>
#include <cmath>

namespace render {

using core::Vec3;

std::vector<Vec3> planeBoxOutline(const core::Grid& grid, const Vec3& pointLps, const Vec3& normalLps) {
  const Vec3 n = normalized(normalLps);
  const auto corners = grid.cornersLps();
  std::vector<Vec3> points;
  // The box's 12 edges join corners whose index bits differ in one place.
  for (int c = 0; c < 8; ++c) {
    for (int bit : {1, 2, 4}) {
      if (c & bit) continue;
      const Vec3& a = corners[static_cast<size_t>(c)];
      const Vec3& b = corners[static_cast<size_t>(c | bit)];
      const double da = dot(a - pointLps, n), db = dot(b - pointLps, n);
      if ((da > 0 && db > 0) || (da < 0 && db < 0) || da == db) continue;
      points.push_back(a + (da / (da - db)) * (b - a));
    }
  }
  if (points.size() < 3) return {};
  Vec3 centre{0, 0, 0};
  for (const Vec3& p : points) centre = centre + p;
  centre = (1.0 / static_cast<double>(points.size())) * centre;
  // Order by angle about the centre in the plane; drop repeats (a plane through a corner).
  const double tolerance = 1e-9 * (1 + norm(corners[7] - corners[0]));
  if (norm(points.front() - centre) < tolerance) return {};
  const Vec3 u = normalized(points.front() - centre);
  const Vec3 v = cross(n, u);
  std::sort(points.begin(), points.end(), [&](const Vec3& p, const Vec3& q) {
    return std::atan2(dot(p - centre, v), dot(p - centre, u)) < std::atan2(dot(q - centre, v), dot(q - centre, u));
  });
  points.erase(std::unique(points.begin(), points.end(), [&](const Vec3& p, const Vec3& q) { return norm(p - q) < tolerance; }),
               points.end());
  if (points.size() > 1 && norm(points.front() - points.back()) < tolerance) points.pop_back();
  if (points.size() < 3) return {};
  return points;
}

}  // namespace render
