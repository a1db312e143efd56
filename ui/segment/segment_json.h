// Segments in a session or autosave (ui/document/session_file): per segment its name,
// colour, opacity, visibility, Frame of Reference, grid, box and the box's voxels run-length coded
// (ui/segment/segment_state.h) in base64. A 30 ml sphere on a 0.7 mm grid is ~2 KB.
#pragma once
#include <QJsonArray>
#include <vector>

#include "ui/segment/segment_state.h"

namespace ui {

QJsonArray segmentsJson(const std::vector<Segment>& segments);
// Throws std::runtime_error naming what is wrong.
std::vector<Segment> segmentsFromJson(const QJsonArray& json);

}  // namespace ui
