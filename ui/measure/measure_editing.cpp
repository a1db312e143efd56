#include "ui/measure/measure_editing.h"

#include <QMouseEvent>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderer.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "ui/measure/measure_tool.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"
#include "ui/views/pane_grab.h"

namespace ui {

MeasureEditing::MeasureEditing(MeasureTool* tool, DvrView* dvr, std::array<MprView*, 3> mpr)
    : QObject(tool), tool_(tool), dvr_(dvr), mpr_(mpr) {
  for (MprView* m : mpr_) m->vtkWidget()->installEventFilter(this);
  dvr_->vtkWidget()->installEventFilter(this);
}

std::array<int, 2> MeasureEditing::pointAt(const MprView& pane, const QPoint& widgetPos) const {
  const std::vector<std::array<int, 2>> shown = tool_->pointsShownIn(pane);
  std::vector<core::Vec3> points;
  for (const auto& [row, index] : shown) points.push_back(tool_->pointsAt(row)[size_t(index)]);
  const int k = pointNear(pane, widgetPos, points, kGrabPx);
  return k < 0 ? std::array<int, 2>{-1, -1} : shown[size_t(k)];
}

int MeasureEditing::nearestOnScreen(int row, const QPointF& logicalPos) const {
  vtkRenderer* r = dvr_->renderer();
  const double ratio = dvr_->vtkWidget()->devicePixelRatioF();
  const double x = logicalPos.x() * ratio, y = (dvr_->vtkWidget()->height() - logicalPos.y()) * ratio;
  int best = -1;
  double bestPx = std::numeric_limits<double>::infinity();
  const std::vector<core::Vec3> points = tool_->pointsAt(row);
  for (size_t i = 0; i < points.size(); ++i) {
    r->SetWorldPoint(points[i].x, points[i].y, points[i].z, 1);
    r->WorldToDisplay();
    const double* d = r->GetDisplayPoint();
    const double px = std::hypot(d[0] - x, d[1] - y);
    if (px < bestPx) {
      bestPx = px;
      best = int(i);
    }
  }
  return best;
}

bool MeasureEditing::repickAt(const QPointF& logicalPos) {
  const bool shift = shiftClick_;
  shiftClick_ = false;
  const int row = tool_->selected();
  if (!shift || row < 0) return false;
  const int index = nearestOnScreen(row, logicalPos);
  if (const std::optional<core::Vec3> p = tool_->pickAtDvr(logicalPos)) {
    tool_->movePoint(row, index, *p);
    announce(row);
  }
  return true;
}

void MeasureEditing::announce(int row) {
  emit tool_->message(QString("%1: %2").arg(tool_->nameAt(row), tool_->valueTextAt(row)), 8000);
}

MprView* MeasureEditing::paneOf(QObject* widget) const {
  for (MprView* m : mpr_)
    if (m->vtkWidget() == widget) return m;
  return nullptr;
}

bool MeasureEditing::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove && type != QEvent::MouseButtonRelease)
    return false;
  auto* mouse = static_cast<QMouseEvent*>(event);
  if (watched == dvr_->vtkWidget()) {
    // Seen before the view's own filter, which emits clicked() from this same release.
    if (type == QEvent::MouseButtonRelease && mouse->button() == Qt::LeftButton)
      shiftClick_ = mouse->modifiers() == Qt::ShiftModifier;
    return false;
  }
  MprView* pane = paneOf(watched);
  if (!pane) return false;
  if (type == QEvent::MouseButtonPress) {
    if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier) return false;
    const std::array<int, 2> grabbed = pointAt(*pane, mouse->pos());
    if (grabbed[0] < 0) return false;  // the pane's (or the tool's) press
    dragPane_ = pane;
    dragged_ = grabbed;
    moved_ = false;
    tool_->beginDrag();  // the whole drag is one undoable step
    tool_->setGrabbed(grabbed[0], grabbed[1]);  // shown larger; it moves with the first mouse move
    return true;
  }
  if (pane != dragPane_) return false;
  // Only a move moves the point: a click on a point leaves it where it was placed.
  if (type == QEvent::MouseMove) moved_ = true;
  if (moved_) tool_->movePoint(dragged_[0], dragged_[1], pane->widgetToLps(mouse->pos()));
  if (type == QEvent::MouseButtonRelease && mouse->button() == Qt::LeftButton) {
    tool_->endDrag(dragged_[0]);
    if (moved_) announce(dragged_[0]);
    dragPane_ = nullptr;
    dragged_ = {-1, -1};
    tool_->setGrabbed(-1, -1);
  }
  return true;
}

}  // namespace ui
