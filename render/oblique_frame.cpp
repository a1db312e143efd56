#include "render/oblique_frame.h"

#include <cmath>
#include <stdexcept>

namespace render {
namespace {

const std::array<Vec3, 3> kNormals{Vec3{0, 0, 1}, Vec3{0, 1, 0}, Vec3{-1, 0, 0}};
const std::array<Vec3, 3> kUps{Vec3{0, -1, 0}, Vec3{0, 0, 1}, Vec3{0, 0, 1}};

}  // namespace

Vec3 rotated(const Vec3& v, const Vec3& k, double angleDeg) {
  const double a = angleDeg * M_PI / 180, c = std::cos(a), s = std::sin(a);
  return c * v + s * cross(k, v) + ((1 - c) * dot(k, v)) * k;
}

ObliqueFrame::ObliqueFrame() { reset(); }

void ObliqueFrame::reset() {
  normals_ = kNormals;
  ups_ = kUps;
}

ObliqueFrame::ObliqueFrame(const std::array<Vec3, 3>& normals, const std::array<Vec3, 3>& ups)
    : normals_(normals), ups_(ups) {
  for (size_t i = 0; i < 3; ++i) {
    if (std::abs(norm(normals[i]) - 1) > 1e-6 || std::abs(norm(ups[i]) - 1) > 1e-6 ||
        std::abs(dot(normals[i], ups[i])) > 1e-6)
      throw std::invalid_argument("oblique planes: each normal and up must be unit and perpendicular");
    for (size_t j = i + 1; j < 3; ++j)
      if (std::abs(dot(normals[i], normals[j])) > 1e-6)
        throw std::invalid_argument("oblique planes: the three normals must be perpendicular");
  }
}

bool ObliqueFrame::operator==(const ObliqueFrame& o) const {
  const auto same = [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  for (size_t i = 0; i < 3; ++i)
    if (!same(normals_[i], o.normals_[i]) || !same(ups_[i], o.ups_[i])) return false;
  return true;
}

bool ObliqueFrame::oblique() const {
  for (size_t p = 0; p < 3; ++p)
    if (norm(normals_[p] - kNormals[p]) > 1e-12 || norm(ups_[p] - kUps[p]) > 1e-12) return true;
  return false;
}

void ObliqueFrame::rotate(MprPane pane, double angleDeg) {
  const size_t p = index(pane);
  // Counter-clockwise as seen in the pane, whose viewer looks along +normal: a right-handed
  // turn about the axis towards the viewer, -normal.
  const Vec3 axis = -1.0 * normals_[p];
  for (size_t q = 0; q < 3; ++q) {
    if (q == p) continue;
    normals_[q] = rotated(normals_[q], axis, angleDeg);
    ups_[q] = rotated(ups_[q], axis, angleDeg);
  }
  // Gram-Schmidt against the fixed normal keeps the three orthonormal to rounding.
  const size_t a = (p + 1) % 3, b = (p + 2) % 3;
  normals_[a] = normalized(normals_[a] - dot(normals_[a], normals_[p]) * normals_[p]);
  normals_[b] = normalized(normals_[b] - dot(normals_[b], normals_[p]) * normals_[p] -
                           dot(normals_[b], normals_[a]) * normals_[a]);
  for (size_t q : {a, b}) ups_[q] = normalized(ups_[q] - dot(ups_[q], normals_[q]) * normals_[q]);
}

SlicePlane ObliqueFrame::plane(MprPane pane, const Vec3& centreLps, int width, int height, double pixelMm) const {
  return makeSlicePlane(centreLps, normal(pane), up(pane), width, height, pixelMm);
}

Vec3 ObliqueFrame::lineDirection(MprPane pane, MprPane other) const {
  return normalized(cross(normal(pane), normal(other)));
}

}  // namespace render
