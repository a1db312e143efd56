#include "phantom/shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phantom {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// Parameter interval [t0, t1] on a line; empty when t0 > t1.
struct Interval {
  double t0 = -kInf;
  double t1 = kInf;
  bool empty() const { return !(t0 <= t1); }
};

Interval intersectIntervals(Interval a, Interval b) {
  return {std::max(a.t0, b.t0), std::min(a.t1, b.t1)};
}

// Coordinates of a vector in the frame's axes (axes^T v).
Vec3 toLocalVector(const Frame& f, Vec3 v) {
  return {dot(column(f.axes, 0), v), dot(column(f.axes, 1), v), dot(column(f.axes, 2), v)};
}
Vec3 toLocalPoint(const Frame& f, Vec3 p) { return toLocalVector(f, p - f.centreLps); }

// Where the line o + t d lies inside the unit ball |x| <= 1 (d need not be unit length).
Interval unitBall(Vec3 o, Vec3 d) {
  const double a = dot(d, d);
  if (a == 0) return dot(o, o) <= 1 ? Interval{} : Interval{1, 0};
  const double halfB = dot(o, d);
  const double c = dot(o, o) - 1;
  const double disc = halfB * halfB - a * c;
  if (disc < 0) return {1, 0};
  // Numerically stable roots (no cancellation between halfB and the root).
  const double q = -(halfB + std::copysign(std::sqrt(disc), halfB));
  if (q == 0) return {0, 0};
  const double r0 = q / a, r1 = c / q;
  return {std::min(r0, r1), std::max(r0, r1)};
}

// Where o + t d lies in the slab |x| <= h of one coordinate.
Interval slab(double o, double d, double h) {
  if (d == 0) return std::abs(o) <= h ? Interval{} : Interval{1, 0};
  const double a = (-h - o) / d, b = (h - o) / d;
  return {std::min(a, b), std::max(a, b)};
}

Interval sphereLine(Vec3 centre, double radius, Vec3 o, Vec3 d) {
  return unitBall((1.0 / radius) * (o - centre), (1.0 / radius) * d);
}

Interval ellipticCylinderLine(const EllipticCylinder& c, Vec3 o, Vec3 d) {
  const Vec3 lo = toLocalPoint(c.frame, o), ld = toLocalVector(c.frame, d);
  // Cross-section: the unit disc after scaling u and v; the w coordinate is ignored.
  const Interval disc = unitBall({lo.x / c.radiusUMm, lo.y / c.radiusVMm, 0},
                                 {ld.x / c.radiusUMm, ld.y / c.radiusVMm, 0});
  return intersectIntervals(disc, slab(lo.z, ld.z, c.halfLengthMm));
}

EllipticCylinder asElliptic(const Cylinder& c) {
  const Vec3 axis = c.endLps - c.startLps;
  return {frameAlong(0.5 * (c.startLps + c.endLps), axis), c.radiusMm, c.radiusMm,
          0.5 * norm(axis)};
}

Interval boxLine(Vec3 lo, Vec3 hi, Vec3 o, Vec3 d) {
  Interval r;
  for (int i = 0; i < 3; ++i) {
    const double centre = 0.5 * (lo[i] + hi[i]), half = 0.5 * (hi[i] - lo[i]);
    r = intersectIntervals(r, slab(o[i] - centre, d[i], half));
  }
  return r;
}

std::vector<Span> toSpans(Interval i) {
  if (i.empty()) return {};
  return {Span{i.t0, i.t1}};
}

struct LineVisitor {
  Vec3 o, d;
  std::vector<Span> operator()(const Sphere& s) const {
    return toSpans(sphereLine(s.centreLps, s.radiusMm, o, d));
  }
  std::vector<Span> operator()(const Ellipsoid& e) const {
    const Vec3 lo = toLocalPoint(e.frame, o), ld = toLocalVector(e.frame, d);
    const Vec3 inv{1 / e.radiiMm.x, 1 / e.radiiMm.y, 1 / e.radiiMm.z};
    return toSpans(unitBall({lo.x * inv.x, lo.y * inv.y, lo.z * inv.z},
                            {ld.x * inv.x, ld.y * inv.y, ld.z * inv.z}));
  }
  std::vector<Span> operator()(const SphericalShell& s) const {
    const Interval outer = sphereLine(s.centreLps, s.outerRadiusMm, o, d);
    if (outer.empty()) return {};
    if (s.innerRadiusMm <= 0) return toSpans(outer);
    const Interval inner = sphereLine(s.centreLps, s.innerRadiusMm, o, d);
    // A tangent to the inner sphere touches the shell's (inclusive) inner boundary only.
    if (inner.empty() || !(inner.t0 < inner.t1)) return toSpans(outer);
    return {Span{outer.t0, inner.t0}, Span{inner.t1, outer.t1}};
  }
  std::vector<Span> operator()(const Cylinder& c) const {
    return toSpans(ellipticCylinderLine(asElliptic(c), o, d));
  }
  std::vector<Span> operator()(const EllipticCylinder& c) const {
    return toSpans(ellipticCylinderLine(c, o, d));
  }
  std::vector<Span> operator()(const Capsule& c) const {
    // A capsule is convex and the union of its cylinder and two end balls, so the line's
    // interval is the hull of the three pieces' intervals.
    Interval hull{kInf, -kInf};
    auto add = [&hull](Interval i) {
      if (i.empty()) return;
      hull.t0 = std::min(hull.t0, i.t0);
      hull.t1 = std::max(hull.t1, i.t1);
    };
    add(sphereLine(c.startLps, c.radiusMm, o, d));
    add(sphereLine(c.endLps, c.radiusMm, o, d));
    if (norm(c.endLps - c.startLps) > 0)
      add(ellipticCylinderLine(asElliptic({c.startLps, c.endLps, c.radiusMm}), o, d));
    return toSpans(hull);
  }
  std::vector<Span> operator()(const Box& b) const {
    return toSpans(boxLine(b.minLps, b.maxLps, o, d));
  }
  std::vector<Span> operator()(const OrientedBox& b) const {
    const Vec3 lo = toLocalPoint(b.frame, o), ld = toLocalVector(b.frame, d);
    Interval r;
    for (int i = 0; i < 3; ++i) r = intersectIntervals(r, slab(lo[i], ld[i], b.halfExtentsMm[i]));
    return toSpans(r);
  }
};

double square(double v) { return v * v; }

struct ContainsVisitor {
  Vec3 p;
  bool operator()(const Sphere& s) const {
    return dot(p - s.centreLps, p - s.centreLps) <= square(s.radiusMm);
  }
  bool operator()(const Ellipsoid& e) const {
    const Vec3 l = toLocalPoint(e.frame, p);
    return square(l.x / e.radiiMm.x) + square(l.y / e.radiiMm.y) + square(l.z / e.radiiMm.z) <= 1;
  }
  bool operator()(const SphericalShell& s) const {
    const double d2 = dot(p - s.centreLps, p - s.centreLps);
    return d2 <= square(s.outerRadiusMm) && d2 >= square(std::max(0.0, s.innerRadiusMm));
  }
  bool operator()(const Cylinder& c) const { return (*this)(asElliptic(c)); }
  bool operator()(const EllipticCylinder& c) const {
    const Vec3 l = toLocalPoint(c.frame, p);
    return square(l.x / c.radiusUMm) + square(l.y / c.radiusVMm) <= 1 &&
           std::abs(l.z) <= c.halfLengthMm;
  }
  bool operator()(const Capsule& c) const {
    const Vec3 axis = c.endLps - c.startLps;
    const double len2 = dot(axis, axis);
    const double s = len2 > 0 ? std::clamp(dot(p - c.startLps, axis) / len2, 0.0, 1.0) : 0.0;
    const Vec3 nearest = c.startLps + s * axis;
    return dot(p - nearest, p - nearest) <= square(c.radiusMm);
  }
  bool operator()(const Box& b) const {
    return p.x >= b.minLps.x && p.x <= b.maxLps.x && p.y >= b.minLps.y && p.y <= b.maxLps.y &&
           p.z >= b.minLps.z && p.z <= b.maxLps.z;
  }
  bool operator()(const OrientedBox& b) const {
    const Vec3 l = toLocalPoint(b.frame, p);
    return std::abs(l.x) <= b.halfExtentsMm.x && std::abs(l.y) <= b.halfExtentsMm.y &&
           std::abs(l.z) <= b.halfExtentsMm.z;
  }
};

Box boxAround(Vec3 centre, Vec3 half) { return {centre - half, centre + half}; }

// Half extents along LPS of a frame-aligned box with the given local half extents.
Vec3 rotatedHalfExtents(const Mat3& axes, Vec3 half) {
  Vec3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i] += std::abs(axes[3 * i + j]) * half[j];
  return r;
}

struct BoundsVisitor {
  Box operator()(const Sphere& s) const {
    return boxAround(s.centreLps, {s.radiusMm, s.radiusMm, s.radiusMm});
  }
  Box operator()(const Ellipsoid& e) const {
    Vec3 half;
    for (int i = 0; i < 3; ++i)
      half[i] = std::sqrt(square(e.frame.axes[3 * i] * e.radiiMm.x) +
                          square(e.frame.axes[3 * i + 1] * e.radiiMm.y) +
                          square(e.frame.axes[3 * i + 2] * e.radiiMm.z));
    return boxAround(e.frame.centreLps, half);
  }
  Box operator()(const SphericalShell& s) const {
    return boxAround(s.centreLps, {s.outerRadiusMm, s.outerRadiusMm, s.outerRadiusMm});
  }
  Box operator()(const Cylinder& c) const { return (*this)(asElliptic(c)); }
  Box operator()(const EllipticCylinder& c) const {
    return boxAround(c.frame.centreLps,
                     rotatedHalfExtents(c.frame.axes, {c.radiusUMm, c.radiusVMm, c.halfLengthMm}));
  }
  Box operator()(const Capsule& c) const {
    const Vec3 r{c.radiusMm, c.radiusMm, c.radiusMm};
    const Vec3 lo{std::min(c.startLps.x, c.endLps.x), std::min(c.startLps.y, c.endLps.y),
                  std::min(c.startLps.z, c.endLps.z)};
    const Vec3 hi{std::max(c.startLps.x, c.endLps.x), std::max(c.startLps.y, c.endLps.y),
                  std::max(c.startLps.z, c.endLps.z)};
    return {lo - r, hi + r};
  }
  Box operator()(const Box& b) const { return b; }
  Box operator()(const OrientedBox& b) const {
    return boxAround(b.frame.centreLps, rotatedHalfExtents(b.frame.axes, b.halfExtentsMm));
  }
};

}  // namespace

Frame frameAlong(Vec3 centreLps, Vec3 wAxis) {
  const Vec3 w = norm(wAxis) > 0 ? normalized(wAxis) : Vec3{0, 0, 1};
  const Vec3 helper = std::abs(w.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(cross(w, helper));
  const Vec3 v = cross(w, u);
  return {centreLps, {u.x, v.x, w.x, u.y, v.y, w.y, u.z, v.z, w.z}};
}

Frame frameRotated(Vec3 centreLps, int axis, double angleDeg) {
  const double a = angleDeg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  switch (axis) {
    case 0: return {centreLps, {1, 0, 0, 0, c, -s, 0, s, c}};
    case 1: return {centreLps, {c, 0, s, 0, 1, 0, -s, 0, c}};
    default: return {centreLps, {c, -s, 0, s, c, 0, 0, 0, 1}};
  }
}

bool contains(const Solid& solid, Vec3 pointLps) {
  return std::visit(ContainsVisitor{pointLps}, solid);
}

std::vector<Span> intersectLine(const Solid& solid, Vec3 originLps, Vec3 direction) {
  return std::visit(LineVisitor{originLps, direction}, solid);
}

std::vector<Span> intersect(const Solid& solid, const Ray& ray) {
  if (norm(ray.direction) == 0) return {};
  std::vector<Span> spans = intersectLine(solid, ray.originLps, normalized(ray.direction));
  std::vector<Span> front;
  for (Span s : spans) {
    if (s.exitMm < 0) continue;
    front.push_back({std::max(0.0, s.entryMm), s.exitMm});
  }
  return front;
}

Box bounds(const Solid& solid) { return std::visit(BoundsVisitor{}, solid); }

}  // namespace phantom
