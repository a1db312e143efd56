// The markups a session makes, as one plain model: picked points (Slicer "Fiducial"), rulers
// ("Line", two points), angles ("Angle", three points, the vertex in the middle) and curves
// ("Curve", the trace's centreline), positions in DICOM LPS mm. Standard library only, so the
// workstation, sightline-cli and the SR writer share it without Qt; markups_file.h reads and
// writes it as a Slicer .mrk.json.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "picking/polyline.h"

namespace markups {

struct Point {
  std::string label;  // e.g. "P-1"
  core::Vec3 positionLps;
  std::string description;  // e.g. "wysiwyp centre, confidence 0.83"
};

struct Line {
  std::string name;  // e.g. "L-1"
  std::array<core::Vec3, 2> pointsLps;
  double lengthMm() const;
};

struct Angle {
  std::string name;  // e.g. "A-1"
  std::array<core::Vec3, 3> pointsLps;  // [1] is the vertex
  double angleDeg() const;  // 0..180; 0 when an arm has no length
};

struct Curve {
  std::string name = "Trace";  // control points are labelled name-1, name-2, ...
  picking::Polyline pointsLps;
  double lengthMm() const { return picking::arcLength(pointsLps); }
};

struct Document {
  std::vector<Point> points;
  std::vector<Line> lines;
  std::vector<Angle> angles;
  std::vector<Curve> curves;
  bool empty() const { return points.empty() && lines.empty() && angles.empty() && curves.empty(); }
};

}  // namespace markups
