#include "picking/scissors.h"

namespace picking {

bool ScissorsCut::operator==(const ScissorsCut& o) const {
  const auto same = [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  if (eyeLps.has_value() != o.eyeLps.has_value()) return false;
  if (eyeLps && !same(*eyeLps, *o.eyeLps)) return false;
  return same(originLps, o.originLps) && same(uAxis, o.uAxis) && same(vAxis, o.vAxis) &&
         polygonMm == o.polygonMm && cutInside == o.cutInside;
}

bool insidePolygon(const std::vector<std::array<double, 2>>& polygon, double u, double v) {
  bool inside = false;
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double ui = polygon[i][0], vi = polygon[i][1], uj = polygon[j][0], vj = polygon[j][1];
    // The edge straddles the horizontal line through v (half-open: vi > v != vj > v) and
    // crosses it to the right of u.
    if ((vi > v) != (vj > v) && u < (uj - ui) * (v - vi) / (vj - vi) + ui) inside = !inside;
  }
  return inside;
}

bool projectOntoCut(const ScissorsCut& cut, Vec3 pLps, double& u, double& v) {
  const Vec3 w = cross(cut.uAxis, cut.vAxis);
  Vec3 q = pLps;
  if (cut.eyeLps) {
    const Vec3 d = pLps - *cut.eyeLps;
    const double along = dot(d, w);
    if (!(along > 0)) return false;
    q = *cut.eyeLps + (dot(cut.originLps - *cut.eyeLps, w) / along) * d;
  }
  const Vec3 r = q - cut.originLps;
  u = dot(r, cut.uAxis);
  v = dot(r, cut.vAxis);
  return true;
}

bool cutAway(const ScissorsCut& cut, Vec3 pLps) {
  double u = 0, v = 0;
  const bool inside = projectOntoCut(cut, pLps, u, v) && insidePolygon(cut.polygonMm, u, v);
  return inside == cut.cutInside;
}

bool cutAway(const std::vector<ScissorsCut>& cuts, Vec3 pLps) {
  for (const ScissorsCut& c : cuts)
    if (cutAway(c, pLps)) return true;
  return false;
}

}  // namespace picking
