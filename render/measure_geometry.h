// What a view draws of one measurement (a ruler's two points, an angle's three, or the
// points placed so far): its segments, its point markers and where its label goes, in LPS
// mm. The 3D view draws a measurement whole; an MPR pane draws only what lies on or crosses
// its slice plane. Standard library only, so the rule is tested without a display.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace render {

struct MeasureGeometry {
  std::vector<std::array<core::Vec3, 2>> segments;
  std::vector<core::Vec3> points;  // end and vertex markers, or where a segment crosses a plane
  std::optional<core::Vec3> labelAt;  // none when nothing of the measurement is drawn
  std::optional<core::Vec3> grabbed;  // the point being dragged, where it is drawn (larger)
  std::string label;
  bool selected = false;
};

// The polyline through points (1, 2 or 3 of them) with a marker at every point; the label
// at the middle of a ruler, at the vertex of an angle. grabbed: the index of the point being
// dragged (-1: none).
MeasureGeometry wholeMeasure(const std::vector<core::Vec3>& points, const std::string& label, int grabbed = -1);

// What a slice plane (a point on it, its unit normal) shows: a segment whose both ends lie
// within toleranceMm of the plane, projected onto it, with its end markers; for a segment
// that crosses the plane further out, a marker where it crosses; a point within tolerance,
// projected. The label goes to the first thing drawn (the vertex first for an angle). The
// grabbed point is marked only where the plane shows it (within tolerance, projected).
MeasureGeometry measureOnPlane(const std::vector<core::Vec3>& points, const std::string& label,
                               const core::Vec3& planePoint, const core::Vec3& planeNormal, double toleranceMm,
                               int grabbed = -1);

}  // namespace render
