// Grabbing a point shown in an MPR pane with the mouse: the curve's control points
// (ui/trace/curve_editor) and the rulers' and angles' points (ui/measure/measure_editing) are grabbed by the
// same rule, on screen distance in logical pixels, so both feel the same under the cursor.
#pragma once
#include <QPoint>
#include <vector>

#include "core/vec3.h"

namespace ui {

class MprView;

// A press this close to a shown point grabs it (logical pixels), for every kind of point.
constexpr double kGrabPx = 8.0;

// Of points (LPS, the ones the pane shows), the index of the one nearest to widgetPos on
// screen if it lies within grabPx logical pixels, else -1.
int pointNear(const MprView& pane, const QPoint& widgetPos, const std::vector<core::Vec3>& points, double grabPx);

}  // namespace ui
