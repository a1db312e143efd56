#include "ui/views/pane_grab.h"

#include <cmath>

#include "ui/views/mpr_view.h"

namespace ui {

int pointNear(const MprView& pane, const QPoint& widgetPos, const std::vector<core::Vec3>& points, double grabPx) {
  int best = -1;
  double bestPx = grabPx;
  for (size_t i = 0; i < points.size(); ++i) {
    // The pane's camera is parallel along its normal: this is the point projected onto the slice.
    const QPointF d = pane.lpsToWidget(points[i]) - QPointF(widgetPos);
    const double px = std::hypot(d.x(), d.y());
    if (px <= bestPx) {
      bestPx = px;
      best = int(i);
    }
  }
  return best;
}

}  // namespace ui
