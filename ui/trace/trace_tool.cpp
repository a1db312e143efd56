#include "ui/trace/trace_tool.h"

#include <QAction>
#include <QMouseEvent>
#include <QVTKOpenGLNativeWidget.h>

#include "ui/loading/open_series.h"
#include "ui/views/dvr_view.h"

namespace ui {

TraceTool::TraceTool(DvrView* dvr, QObject* parent) : QObject(parent), dvr_(dvr) {
  toolAction_ = new QAction("&Trace", this);
  toolAction_->setCheckable(true);
  toolAction_->setShortcut(Qt::Key_T);
  toolAction_->setToolTip("Trace: drag along a vessel in the 3D view to trace its centreline (T; Ctrl+drag at any time)");
  recentreAction_ = new QAction("&Recentre Traced Curve", this);
  recentreAction_->setCheckable(true);
  recentreAction_->setChecked(true);
  recentreAction_->setToolTip("Move the traced curve onto the vessel's axis in its cross-section");
  dvr_->vtkWidget()->installEventFilter(this);
}

TraceTool::~TraceTool() = default;

void TraceTool::setSeries(std::shared_ptr<const OpenSeries> series) {
  tracer_.reset();
  picker_.reset();
  series_ = std::move(series);
}

void TraceTool::sceneChanged() {
  tracer_.reset();
  picker_.reset();
}

void TraceTool::begin() {
  if (!series_) return;
  // The Picker copies what it needs from the scene (the TF's tables); the voxels stay the
  // series', which outlives it. Prepared once per scene, not per stroke.
  if (!picker_) picker_ = std::make_unique<picking::Picker>(series_->scene);
  picking::TraceOptions options;
  options.recentre = recentreAction_->isChecked();
  tracer_ = std::make_unique<picking::Tracer>(*picker_, options);
  rays_.clear();
  points_.clear();
  curve_.clear();
  status_ = picking::TraceStatus::NotStarted;
  gaps_ = 0;
  inGap_ = false;
}

bool TraceTool::moveTo(const QPointF& logicalPos) {
  if (!tracer_) return false;
  picking::Ray ray;
  if (!dvr_->rayAt(logicalPos, ray)) return true;  // outside the view: nothing to add
  const picking::TraceStep step = tracer_->add(ray);
  rays_.push_back(ray);
  points_ = tracer_->points();
  if (step.status == picking::TraceStatus::Bridging) inGap_ = true;
  else if (step.status == picking::TraceStatus::Tracing && inGap_) {
    ++gaps_;
    inGap_ = false;
  }
  status_ = step.status;
  emit message(progressText(), 0);
  return true;
}

QString TraceTool::progressText() const {
  int traced = 0;
  for (const auto& p : points_) traced += p.has_value();
  QString text = QString("Trace: %1 of %2 moves on the structure, %3 gap%4 bridged")
                     .arg(traced).arg(points_.size()).arg(gaps_).arg(gaps_ == 1 ? "" : "s");
  if (status_ == picking::TraceStatus::Bridging) text += " - bridging a gap";
  if (status_ == picking::TraceStatus::Ended) text += " - trace ended: the structure was lost";
  if (status_ == picking::TraceStatus::NotStarted) text += " - nothing visible yet";
  return text;
}

void TraceTool::end() {
  if (!tracer_) return;
  curve_ = tracer_->curve();
  status_ = tracer_->status();
  tracer_.reset();
  if (status_ == picking::TraceStatus::NotStarted) {
    emit message("Trace ended: nothing visible along the stroke; no curve", 8000);
    return;
  }
  if (curve_.empty()) {
    emit message("Trace ended: too short for a curve (" + QString(picking::traceStatusText(status_)) + ")", 8000);
    return;
  }
  QString text = progressText() + QString("; curve %1 mm").arg(picking::arcLength(curve_), 0, 'f', 1);
  emit message(text, 8000);
  emit traced(curve_);
}

bool TraceTool::eventFilter(QObject* watched, QEvent* event) {
  if (watched != dvr_->vtkWidget() || !series_) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* e = static_cast<QMouseEvent*>(event);
      const bool wanted = toolAction_->isChecked() || (e->modifiers() & Qt::ControlModifier);
      if (e->button() != Qt::LeftButton || !wanted) return false;
      begin();
      moveTo(e->localPos());
      return true;
    }
    case QEvent::MouseMove:
      if (!tracer_) return false;
      moveTo(static_cast<QMouseEvent*>(event)->localPos());
      return true;
    case QEvent::MouseButtonRelease:
      if (!tracer_ || static_cast<QMouseEvent*>(event)->button() != Qt::LeftButton) return false;
      end();
      return true;
    case QEvent::MouseButtonDblClick:
      return toolAction_->isChecked();  // no maximise toggle in the middle of tracing
    default:
      return false;
  }
}

}  // namespace ui
