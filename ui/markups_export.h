// Picked points as a 3D Slicer markups file (.mrk.json), so Slicer opens them.
// Positions are LPS millimetres and the file says so ("coordinateSystem": "LPS").
#pragma once
#include <QString>
#include <vector>

#include "core/vec3.h"

namespace ui {

struct Markup {
  QString label;            // e.g. "P-1"
  core::Vec3 positionLps;
  QString description;      // e.g. "wysiwyp centre, confidence 0.83"
};

// The JSON text of one Slicer "Fiducial" markup node holding the given points.
QByteArray markupsJson(const std::vector<Markup>& points);

// Writes markupsJson() to path. Returns false and sets *error on failure.
bool writeMarkups(const QString& path, const std::vector<Markup>& points, QString* error);

}  // namespace ui
