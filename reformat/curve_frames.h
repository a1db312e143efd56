// Frames along a curve for reformatting: points evenly spaced by arc length, each with a unit
// tangent and two normals that turn as little as possible about the tangent (a
// rotation-minimizing frame, by double reflection; Wang et al., ACM TOG 2008), so a
// straightened image does not twist where the curve does.
#pragma once
#include <vector>

#include "picking/polyline.h"

namespace reformat {

using picking::Vec3;

struct CurveFrame {
  Vec3 pointLps;
  Vec3 tangent, normal, binormal;  // right-handed: binormal = tangent x normal
  double arcLengthMm = 0;
};

// Frames spacingMm apart from the curve's start to its end (the last one at the end).
// The first normal is the direction perpendicular to the first tangent closest to the
// patient's anterior (-y, LPS), or to its left (+x) for a curve starting along y, then
// turned by rotationDeg about the tangent; every later frame follows it without twist.
// Throws std::invalid_argument for fewer than two distinct points, a non-finite
// coordinate or a non-positive spacing.
std::vector<CurveFrame> curveFrames(const picking::Polyline& curve, double spacingMm, double rotationDeg = 0);

// Rotates v about the unit axis by angleDeg (right-handed).
Vec3 rotateAbout(Vec3 v, Vec3 axis, double angleDeg);

}  // namespace reformat
