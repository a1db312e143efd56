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

// Each markup's frameOfReferenceUid is the DICOM Frame of Reference its positions are in
// (empty: unknown, e.g. a file from another program or a volume without DICOM headers).

struct Point {
  std::string label;  // e.g. "P-1"
  core::Vec3 positionLps;
  std::string description;  // e.g. "wysiwyp centre, confidence 0.83"
  std::string frameOfReferenceUid = {};
};

struct Line {
  std::string name;  // e.g. "L-1"
  std::array<core::Vec3, 2> pointsLps;
  std::string frameOfReferenceUid = {};
  double lengthMm() const;
};

struct Angle {
  std::string name;  // e.g. "A-1"
  std::array<core::Vec3, 3> pointsLps;  // [1] is the vertex
  std::string frameOfReferenceUid = {};
  double angleDeg() const;  // 0..180; 0 when an arm has no length
};

struct Curve {
  std::string name = "Trace";  // control points are labelled name-1, name-2, ...
  picking::Polyline pointsLps;
  std::string frameOfReferenceUid = {};
  double lengthMm() const { return picking::arcLength(pointsLps); }
};

// Whose images a file's markups were made on. Sightline writes it (a "provenance" object
// beside Slicer's "markups", which Slicer ignores) so that opening the file on another
// patient or in another Frame of Reference can be refused; empty when not recorded.
struct Provenance {
  std::string patientId, patientName, studyUid, frameOfReferenceUid;
  bool empty() const { return patientId.empty() && patientName.empty() && studyUid.empty() && frameOfReferenceUid.empty(); }
};

struct Document {
  std::vector<Point> points;
  std::vector<Line> lines;
  std::vector<Angle> angles;
  std::vector<Curve> curves;
  Provenance provenance = {};
  bool empty() const { return points.empty() && lines.empty() && angles.empty() && curves.empty(); }
};

}  // namespace markups
