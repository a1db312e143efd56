// The 3D Slicer markups file (.mrk.json, schema v1.0.3) for markups::Document: one Fiducial
// node with every point (when there are any), then one node per Line, Angle and Curve, each
// "coordinateSystem": "LPS", mm, with Slicer's measurement (length mm / angle deg); numbers
// shortest round-trip, so a written file reads back exactly. Qt Core (JSON) only.
#pragma once
#include <stdexcept>
#include <string>

#include "markups/markups.h"

namespace markups {

// One line naming the file and the problem.
class MarkupsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string markupsJson(const Document& document);

// Refuses (MarkupsError, nothing written) what the reader would: a non-finite coordinate or a
// curve of fewer than two points; an existing file is only replaced once the new one is complete.
void writeMarkupsFile(const std::string& path, const Document& document);

// What the reader does with node types it has no model for (Slicer's Plane, ClosedCurve, ROI).
enum class OtherNodes { Refuse, Skip };

// Reads a markups file Slicer or Sightline wrote. LPS is kept, RAS converted (x and y
// negated), um scaled to mm; control points whose positionStatus is "missing" are skipped.
// Throws MarkupsError and returns nothing partial for: not a readable regular file, over
// 64 MiB, not JSON (NaN is not JSON), a "@schema" that is not the markups schema, no
// "markups" array, another coordinate system or unit, a position that is not three finite
// numbers, a Line without two, an Angle without three or a Curve with fewer than two points,
// and (OtherNodes::Refuse) a node of another type.
Document readMarkupsFile(const std::string& path, OtherNodes other = OtherNodes::Refuse);

}  // namespace markups
