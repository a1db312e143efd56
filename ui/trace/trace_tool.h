// Trace mode in the 3D view (docs/trace.md): while the Trace tool is on (T), or with
// Ctrl+left-drag at any time, a left-drag in the DVR is a stroke. Every mouse move casts the
// ray under the cursor (DvrView::rayAt) and feeds it to one picking::Tracer on the open
// series' scene, the code `sightline-cli trace` runs; on release the tracer's curve (thinned,
// smoothed and, with Recentre on, recentred) is handed on. An event filter on the DVR's
// vtkWidget(), installed after the pane's own, sees the drag first and keeps it from rotating.
#pragma once
#include <QObject>
#include <QPointF>
#include <memory>
#include <vector>

#include "picking/trace.h"

class QAction;

namespace ui {

class DvrView;
struct OpenSeries;

class TraceTool : public QObject {
  Q_OBJECT
 public:
  TraceTool(DvrView* dvr, QObject* parent);
  ~TraceTool() override;

  void setSeries(std::shared_ptr<const OpenSeries> series);  // ends a stroke in progress
  void sceneChanged();  // the next stroke picks on the new TF

  QAction* toolAction() const { return toolAction_; }          // checkable, key T
  QAction* recentreAction() const { return recentreAction_; }  // checkable, on

  // A stroke, as the mouse drives it (and tests and the benchmark with synthetic positions).
  void begin();
  // One mouse move at a logical widget point; false when no stroke is in progress.
  bool moveTo(const QPointF& logicalPos);
  void end();  // emits traced() with a curve, or a status message without one
  bool stroking() const { return tracer_ != nullptr; }

  // The last stroke: the rays cast, the tracer's per-ray points and its curve.
  const std::vector<picking::Ray>& rays() const { return rays_; }
  const std::vector<std::optional<picking::Vec3>>& points() const { return points_; }
  const picking::Polyline& curve() const { return curve_; }
  picking::TraceStatus status() const { return status_; }
  int gapsBridged() const { return gaps_; }

 signals:
  void traced(const picking::Polyline& curve);  // a stroke that gave a curve
  void message(const QString& text, int timeoutMs);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QString progressText() const;

  DvrView* dvr_;
  QAction* toolAction_;
  QAction* recentreAction_;
  std::shared_ptr<const OpenSeries> series_;
  std::unique_ptr<picking::Picker> picker_;  // prepared at the first stroke on a scene
  std::unique_ptr<picking::Tracer> tracer_;  // the stroke in progress
  std::vector<picking::Ray> rays_;
  std::vector<std::optional<picking::Vec3>> points_;
  picking::Polyline curve_;
  picking::TraceStatus status_ = picking::TraceStatus::NotStarted;
  int gaps_ = 0;  // runs of bridged rays that the trace came back from
  bool inGap_ = false;
};

}  // namespace ui
