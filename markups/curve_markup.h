// A curve as a 3D Slicer "Curve" markup (.mrk.json, schema markups-schema-v1.0.3): the
// traced centreline's control points in LPS millimetres, so Slicer opens it as a curve and
// sightline-cli cpr and the workstation read it back.
#pragma once
#include <string>

#include "picking/polyline.h"

namespace markups {

struct CurveMarkup {
  std::string name = "Trace";  // Slicer's node name; control points are labelled name-1, -2, ...
  picking::Polyline pointsLps;
};

// The file's text: one Curve node, "coordinateSystem": "LPS", "coordinateUnits": "mm",
// shortest round-trip numbers, its length as a measurement.
std::string curveMarkupJson(const CurveMarkup& curve);

// Throws std::runtime_error with one line naming the file and the problem when the curve
// has fewer than two points or a non-finite coordinate, or the file cannot be written; an
// existing file is only replaced once the new one is complete.
void writeCurveMarkup(const std::string& path, const CurveMarkup& curve);

// Reads the first Curve node of a markups file. Accepts LPS or RAS coordinates (RAS is
// converted: x and y negated) in mm or um; control points whose positionStatus is "missing"
// are skipped. Throws std::runtime_error with one line naming the file and the problem: not
// a readable regular file, over 16 MiB, not JSON, no markups array, no Curve node, an
// unknown coordinate system or unit, a malformed or non-finite position, fewer than two
// points.
CurveMarkup readCurveMarkup(const std::string& path);

}  // namespace markups
