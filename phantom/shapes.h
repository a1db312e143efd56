// Analytic solids in patient space (LPS, mm), each with an exact point test and an exact
// ray intersection. Plain value types; free functions do the geometry.
#pragma once
#include <string>
#include <variant>
#include <vector>

#include "core/vec3.h"
#include "picking/ray.h"

namespace phantom {

using core::column;
using core::Mat3;
using core::mul;
using core::Vec3;
using picking::Ray;

// One interval of a ray inside a solid: ray parameters in mm along the normalised ray
// direction, measured from the ray origin (entryMm <= exitMm).
struct Span {
  double entryMm = 0;
  double exitMm = 0;
};

// A local frame: origin and orthonormal axes (columns of `axes` are the local u, v, w
// directions in LPS). Shapes that can be oriented are defined in such a frame.
struct Frame {
  Vec3 centreLps;
  Mat3 axes = core::kIdentity3;
};

// A frame whose w axis points along `wAxis` (u, v chosen perpendicular to it).
Frame frameAlong(Vec3 centreLps, Vec3 wAxis);
// A frame rotated by `angleDeg` about the LPS axis `axis` (0 = x, 1 = y, 2 = z).
Frame frameRotated(Vec3 centreLps, int axis, double angleDeg);

struct Sphere {
  Vec3 centreLps;
  double radiusMm = 1;
};

// Semi-axes along the frame's u, v, w axes.
struct Ellipsoid {
  Frame frame;
  Vec3 radiiMm{1, 1, 1};
};

// The points whose distance from the centre lies in [innerRadiusMm, outerRadiusMm].
struct SphericalShell {
  Vec3 centreLps;
  double innerRadiusMm = 0.5;
  double outerRadiusMm = 1;
};

// Flat-capped circular cylinder from startLps to endLps (a vessel segment).
struct Cylinder {
  Vec3 startLps;
  Vec3 endLps;
  double radiusMm = 1;
};

// Flat-capped cylinder with an elliptic cross-section: radii along the frame's u and v,
// extent +-halfLengthMm along w (a body outline).
struct EllipticCylinder {
  Frame frame;
  double radiusUMm = 1;
  double radiusVMm = 1;
  double halfLengthMm = 1;
};

// Cylinder with hemispherical caps: all points within radiusMm of the segment.
struct Capsule {
  Vec3 startLps;
  Vec3 endLps;
  double radiusMm = 1;
};

struct Box {
  Vec3 minLps;
  Vec3 maxLps;
};

// Box with half extents along the frame's u, v, w axes.
struct OrientedBox {
  Frame frame;
  Vec3 halfExtentsMm{1, 1, 1};
};

using Solid = std::variant<Sphere, Ellipsoid, SphericalShell, Cylinder, EllipticCylinder,
                           Capsule, Box, OrientedBox>;

// A solid filled with one value (HU for CT), named so tests can report what a ray hit.
struct Shape {
  Solid solid;
  double value = 0;
  std::string name;
};

// Boundary points count as inside.
bool contains(const Solid& solid, Vec3 pointLps);

// The parts of the ray (t >= 0, t in mm along the normalised direction) inside the solid,
// sorted by entry. Empty when the ray misses or its direction is zero.
std::vector<Span> intersect(const Solid& solid, const Ray& ray);

// The same for the whole line origin + t * direction, t unclipped and in units of the
// direction's length (not normalised). The voxelizer uses this for grid rows.
std::vector<Span> intersectLine(const Solid& solid, Vec3 originLps, Vec3 direction);

// An axis-aligned box containing the solid (for culling).
Box bounds(const Solid& solid);

}  // namespace phantom
