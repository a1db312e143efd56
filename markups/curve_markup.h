// A traced curve as a 3D Slicer "Curve" markup: the trace's and sightline-cli cpr's view of
// the one markups library (markups_file.h), which does the reading and writing.
#pragma once
#include <string>

#include "markups/markups_file.h"

namespace markups {

using CurveMarkup = Curve;

// A file with just this curve (its length as a measurement).
std::string curveMarkupJson(const CurveMarkup& curve);

// Throws MarkupsError (one line naming the file) when the curve has fewer than two points or
// a non-finite coordinate, or the file cannot be written.
void writeCurveMarkup(const std::string& path, const CurveMarkup& curve);

// The first Curve node of a markups file; nodes of types Sightline has no model for are
// skipped. Throws MarkupsError for what readMarkupsFile refuses and for a file without a curve.
CurveMarkup readCurveMarkup(const std::string& path);

}  // namespace markups
