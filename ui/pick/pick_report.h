// One click's picking work: the selected method's answer, plus WYSIWYP's ray profile and
// every method's pick along the same ray for the profile plot, and the status-bar text.
#pragma once
#include <QString>
#include <vector>

#include "picking/pick.h"
#include "ui/measure/profile_plot.h"

namespace ui {

struct PickReport {
  picking::Ray ray;
  picking::Method method = picking::Method::Wysiwyp;
  picking::Position position = picking::Position::Centre;
  picking::PickResult result;   // what the selected method places
  picking::PickResult wysiwyp;  // with its profile, for the plot
  std::vector<ProfileMarker> markers;
};

PickReport pickAllMethods(const picking::Scene& scene, const picking::Ray& ray, picking::Method method,
                          picking::Position position);

// In a clinician's words, e.g. "Centre of the visible structure at (12.0, -3.5, 40.2) mm LPS,
// 35.1 mm deep, confidence 0.91" or "Nothing picked: nothing visible along this ray". Depth
// is measured from where the ray enters the volume.
QString pickSummary(const PickReport& report);
// The same pick in the method's own terms (its name, the opacity jump and runner-up): the
// status bar's tooltip and each pick's description in exports.
QString pickDetails(const PickReport& report);

}  // namespace ui
