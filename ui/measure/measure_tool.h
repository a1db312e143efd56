// The ruler and angle tools (docs/ui.md, "Measurements"). While one is on (toolbar, Measure
// menu, M / A), each left click places the next point: in an MPR pane on the slice plane
// under the cursor, in the 3D view at the WYSIWYP pick of the click's ray (the front of the
// picked structure by default, since one measures surfaces; the pick method is the Pick
// menu's). Two points make a ruler, three an angle (the second is the vertex); Escape drops
// the points placed so far. The measurements are the study document's (ui/document): every
// placement, move and deletion is an undoable step of it (a drag one step); the tool keeps
// them as a plain markups::Document (lines, angles, and curves read from files), as the
// document holds them, and draws those on this series' Frame of Reference in every pane
// with render::MeasureOverlay: whole in the 3D view, what lies on or crosses the slice in an
// MPR pane (redrawn on MprView::planeChanged). It installs its own event filter on each MPR
// pane's vtkWidget(), so the panes' code is unchanged; the 3D view's clicks come from
// DvrView::clicked, so dragging there still rotates. Placed points are edited (dragged in an
// MPR pane, re-picked in the 3D view) by ui/measure/measure_editing through movePoint().
#pragma once
#include <QObject>
#include <QPoint>
#include <QPointF>
#include <QString>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "markups/markups.h"
#include "picking/pick.h"

class QAction;
class QWidget;

namespace render {
class MeasureOverlay;
}

namespace ui {

class DvrView;
class MeasureEditing;
class MprView;
class PickMethodChoice;
class StudyDocument;
struct OpenSeries;

class MeasureTool : public QObject {
  Q_OBJECT
 public:
  enum class Kind { None, Ruler, Angle };

  // window: where the actions' shortcuts live.
  MeasureTool(DvrView* dvr, std::array<MprView*, 3> mpr, const PickMethodChoice* choice, QWidget* window);
  ~MeasureTool() override;

  void setSeries(std::shared_ptr<const OpenSeries> series);  // drops the points being placed
  void setDocument(StudyDocument* document);  // the measurements shown and edited are its

  QAction* rulerAction() const { return rulerAction_; }    // M
  QAction* angleAction() const { return angleAction_; }    // A
  QAction* centreAction() const { return centreAction_; }  // endpoints at the pick's centre
  Kind kind() const { return kind_; }
  void setKind(Kind kind);  // None: placing ends; any change drops the points placed so far
  bool active() const { return kind_ != Kind::None; }
  picking::Position pickPosition() const;

  // A click in the 3D view (DvrView::clicked) that is the tool's: a Shift+click re-picking
  // the selected measurement's point (ui/measure/measure_editing), or the next point while placing.
  // false: the click is not the tool's (click-to-slice).
  bool takeDvrClick(const QPointF& logicalPos);
  // The pick along a 3D-view click's ray with the tool's options (the Pick menu's method, the
  // front unless Measure at Pick Centre); none, saying why in message(), when nothing is visible.
  std::optional<core::Vec3> pickAtDvr(const QPointF& logicalPos);
  // The next point of the measurement being placed. placeAtDvr returns false when nothing
  // is visible at the click.
  bool placeAtDvr(const QPointF& logicalPos);
  void placeAtMpr(MprView* pane, const QPoint& widgetPos);
  void placePoint(const core::Vec3& lps);
  const std::vector<core::Vec3>& pendingPoints() const { return pending_; }

  // Rows of the dock: the lines first, then the angles.
  const markups::Document& measurements() const { return measurements_; }
  int count() const;
  QString nameAt(int row) const;
  QString valueTextAt(int row) const;  // "42.3 mm", "90.0 deg"
  core::Vec3 focusPointAt(int row) const;  // a ruler's middle, an angle's vertex
  // Placed on this series' Frame of Reference (or on an unknown one): drawn and editable
  // here; the others are listed as "not on this series".
  bool onSeries(int row) const;
  void remove(int row);
  void clear();
  void select(int row);  // -1: none; else highlights it and emits focusRequested
  int selected() const { return selected_; }

  // Editing placed points (ui/measure/measure_editing). A point is {row, index}: index 0..1 on a
  // ruler, 0..2 on an angle (1 the vertex).
  std::vector<core::Vec3> pointsAt(int row) const;
  std::vector<std::array<int, 2>> pointsShownIn(const MprView& pane) const;  // as the pane draws them
  void movePoint(int row, int index, const core::Vec3& lps);  // redraws; the dock's value follows
  // A drag of a point: the moves between them make one undoable step.
  void beginDrag();
  void endDrag(int row);
  void setGrabbed(int row, int index);  // drawn larger while dragged; -1: none

 signals:
  void measurementsChanged();
  void focusRequested(const core::Vec3& lps);
  void message(const QString& text, int timeoutMs);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void finishMeasurement();
  void syncFromDocument();
  void commit(const markups::Document& next, const QString& what);  // a step, or a drag's update
  std::string frameOfReference() const;  // the series'
  void redraw();             // every pane's overlay, then one render of each
  void updatePane(int pane);  // an MPR pane's overlay for its current plane, no render
  void scheduleRender();
  QString nextName(char prefix) const;

  DvrView* dvr_;
  std::array<MprView*, 3> mpr_;
  const PickMethodChoice* choice_;
  std::shared_ptr<const OpenSeries> series_;
  StudyDocument* document_ = nullptr;
  bool forceRedraw_ = false;  // the next sync redraws even unchanged measurements
  QAction* rulerAction_;
  QAction* angleAction_;
  QAction* centreAction_;
  Kind kind_ = Kind::None;
  std::vector<core::Vec3> pending_;
  markups::Document measurements_;
  int selected_ = -1;
  std::array<int, 2> grabbed_{-1, -1};
  MeasureEditing* editing_;

  std::unique_ptr<render::MeasureOverlay> dvrOverlay_;
  std::array<std::unique_ptr<render::MeasureOverlay>, 3> mprOverlays_;
  std::array<QPoint, 3> pressPos_{};
  std::array<bool, 3> pressed_{};
  bool renderPending_ = false;
};

}  // namespace ui
