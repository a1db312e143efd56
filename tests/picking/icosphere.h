// A subdivided icosahedron on a sphere: the test meshes of the surface tests (picking,
// meshio, render). Every vertex lies on the sphere; the flat faces sit inside it by at most
// the sagitta r (1 - cos(edge angle / sqrt(3))), ~0.04 mm for r = 12 mm at 4 subdivisions.
#pragma once
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "picking/surface.h"

namespace picking_test {

inline picking::TriangleMesh icosphere(core::Vec3 centre, double radiusMm, int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<core::Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                               {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p = core::normalized(p);
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(core::normalized(0.5 * (v[a] + v[b])));
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  picking::TriangleMesh m;
  for (const auto& p : v) m.verticesLps.push_back(centre + radiusMm * p);
  m.triangles = std::move(f);
  return m;
}

// Every crossing by brute force over all triangles (no hierarchy, no merging): the truth.
inline std::vector<double> bruteForceCrossings(const picking::TriangleMesh& m, core::Vec3 o, core::Vec3 unit) {
  std::vector<double> s;
  for (const auto& t : m.triangles) {
    const auto h = picking::intersectTriangle(o, unit, m.verticesLps[t[0]], m.verticesLps[t[1]], m.verticesLps[t[2]]);
    if (h.hit && h.s >= 0) s.push_back(h.s);
  }
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace picking_test
