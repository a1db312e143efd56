// Polylines in patient space (LPS mm): arc length, resampling, thinning and smoothing.
// The trace turns its picks into a curve with these, and reformat/ walks the curve with them.
#pragma once
#include <vector>

#include "core/vec3.h"

namespace picking {

using core::Vec3;

using Polyline = std::vector<Vec3>;

double arcLength(const Polyline& line);
// Cumulative arc length at each vertex (0 at the first).
std::vector<double> arcLengths(const Polyline& line);
// The point at arc length s (clamped to [0, length]); the line must not be empty.
Vec3 pointAtArcLength(const Polyline& line, const std::vector<double>& cumulative, double s);
// Unit tangent at arc length s: the direction of the segment there, averaged with its
// neighbour within half a segment of a vertex so the tangent turns smoothly.
Vec3 tangentAtArcLength(const Polyline& line, const std::vector<double>& cumulative, double s);
// Points spacingMm apart along the line, first and last included (the last gap may be shorter).
Polyline resample(const Polyline& line, double spacingMm);
// Keeps the first point, then each point at least minSpacingMm from the last kept one, and
// the last point (replacing a kept point closer than minSpacingMm to it).
Polyline thin(const Polyline& line, double minSpacingMm);
// Gaussian smoothing along the arc length (sigma in mm), ends held in place; a line of
// fewer than 3 points or sigma <= 0 is returned as it is.
Polyline smooth(const Polyline& line, double sigmaMm);

}  // namespace picking
