// The 3D Slicer markups file (.mrk.json) Sightline writes and reads: picked points
// (Fiducial), rulers (Line, two points) and angles (Angle, three points, the vertex in the
// middle), positions in LPS mm. Qt Core only (JSON), so it builds and is tested without the
// GUI, like the transfer-function file.
#pragma once
#include <QByteArray>
#include <QString>

#include <array>
#include <stdexcept>
#include <vector>

#include "core/vec3.h"

namespace ui {

struct MarkupPoint {
  QString label;  // e.g. "P-1"
  core::Vec3 positionLps;
  QString description;  // e.g. "wysiwyp centre, confidence 0.83"
};

struct LineMarkup {
  QString name;  // e.g. "L-1"
  std::array<core::Vec3, 2> pointsLps;
};

struct AngleMarkup {
  QString name;  // e.g. "A-1"
  std::array<core::Vec3, 3> pointsLps;  // [1] is the vertex
};

struct Markups {
  std::vector<MarkupPoint> points;
  std::vector<LineMarkup> lines;
  std::vector<AngleMarkup> angles;
  bool empty() const { return points.empty() && lines.empty() && angles.empty(); }
};

double lengthMm(const LineMarkup& line);
double angleDeg(const AngleMarkup& angle);  // 0..180; 0 when an arm has no length

// One node per markup: a Fiducial node with every point (when there are any), then one Line
// and one Angle node each, with Slicer's "length" (mm) / "angle" (deg) measurement.
QByteArray markupsJson(const Markups& markups);

// Writes markupsJson(); returns false and sets *error (naming the path) on failure.
bool writeMarkupsFile(const QString& path, const Markups& markups, QString* error);

// A file that is not a markups file, has a node of another type, a control point without
// three finite coordinates, a Line without two or an Angle without three points, or a
// coordinate system other than LPS and RAS (RAS is converted: x and y negated).
class MarkupsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a markups file Slicer or Sightline wrote. Throws MarkupsError (one line, naming the
// file) and returns nothing partial.
Markups readMarkupsFile(const QString& path);

}  // namespace ui
