// Editing rulers and angles after they are placed (docs/ui.md, "Measurements"), the model
// being ui/measure/measure_tool's. In an MPR pane a left press within kGrabPx of a measurement point
// the pane shows grabs it, whether or not a tool is on; moving drags it in that slice plane
// (to the slice point under the cursor) and the release ends the drag. As ui/trace/curve_editor's
// control-point drags (the same grab rule, ui/views/pane_grab): an event filter on each pane's
// vtkWidget(), installed after the pane's own and the tool's, takes only presses that start on
// a point, so every other press keeps its meaning. In the 3D view, a Shift+click with a
// measurement selected in the dock moves that measurement's point nearest to the click on
// screen to the pick at the click (as placement picks: the front by default).
#pragma once
#include <QObject>
#include <QPoint>
#include <QPointF>
#include <array>

namespace ui {

class DvrView;
class MeasureTool;
class MprView;

class MeasureEditing : public QObject {
  Q_OBJECT
 public:

  MeasureEditing(MeasureTool* tool, DvrView* dvr, std::array<MprView*, 3> mpr);

  // The measurement point {row, index} this pane shows within kGrabPx of a widget position,
  // or {-1, -1}.
  std::array<int, 2> pointAt(const MprView& pane, const QPoint& widgetPos) const;
  // A 3D-view click (DvrView::clicked): when it was a Shift+click with a measurement
  // selected, re-picks that measurement's nearest point and returns true (a miss moves
  // nothing and says why); else false.
  bool repickAt(const QPointF& logicalPos);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  MprView* paneOf(QObject* widget) const;
  int nearestOnScreen(int row, const QPointF& logicalPos) const;  // in the 3D view
  void announce(int row);  // the edited measurement's new value in the status bar

  MeasureTool* tool_;
  DvrView* dvr_;
  std::array<MprView*, 3> mpr_;
  MprView* dragPane_ = nullptr;
  std::array<int, 2> dragged_{-1, -1};
  bool moved_ = false;  // since the press
  bool shiftClick_ = false;  // the last left release in the 3D view had Shift held
};

}  // namespace ui
