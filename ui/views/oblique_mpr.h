// Double-oblique MPR (docs/mpr.md, "Double-oblique MPR"): a handle on each crosshair line;
// dragging it in one pane turns the other two planes about that pane's normal through the
// crosshair centre (render::ObliqueFrame keeps the three orthonormal). Each pane then shows
// and scrolls along its own normal. The planes' cuts with the volume are outlined in the 3D
// view (toggleable). Works through the panes' public seams only: setFrame/setCrossLines,
// an event filter on each pane's vtkWidget() (installed after the pane's own, so it sees a
// press on a handle first and keeps it) and an actor in the 3D view's renderer.
#pragma once
#include <QObject>
#include <array>
#include <memory>

#include "render/oblique_frame.h"

class QAction;

namespace render {
class MprOutlines;
}

namespace ui {

class DvrView;
class MprView;

class ObliqueMpr : public QObject {
  Q_OBJECT
 public:
  // panes: axial, coronal, sagittal (render::MprPane order).
  ObliqueMpr(std::array<MprView*, 3> panes, DvrView* dvr, QObject* parent);
  ~ObliqueMpr() override;

  void rotate(render::MprPane pane, double degrees);  // what a handle drag does
  void reset();                                       // back to the patient planes
  void setFrame(const render::ObliqueFrame& frame);   // undo, a session: no rotated()
  const render::ObliqueFrame& frame() const { return frame_; }

  QAction* resetAction() const { return resetAction_; }
  QAction* outlinesAction() const { return outlinesAction_; }  // checkable: outlines in the 3D view
  bool outlinesShown() const;
  int outlineCount() const;  // plane outlines drawn in the 3D view now

  // The handle (0..3: line 0 both sides, then line 1) of a pane under a widget point, or -1.
  int handleAt(render::MprPane pane, const QPointF& widgetPos) const;
  QPointF handlePosition(render::MprPane pane, int handle) const;  // logical widget pixels

 signals:
  void rotated();  // the frame turned (a drag step or reset)
  // A handle drag: the turns between them make one change of the document.
  void dragStarted();
  void dragFinished();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void apply();  // frame -> panes' planes and crosshair lines
  void scheduleOutlines();
  void updateOutlines();
  double angleAt(render::MprPane pane, const QPointF& widgetPos) const;  // degrees, counter-clockwise

  std::array<MprView*, 3> panes_;
  DvrView* dvr_;
  render::ObliqueFrame frame_;
  std::unique_ptr<render::MprOutlines> outlines_;
  QAction* resetAction_ = nullptr;
  QAction* outlinesAction_ = nullptr;
  bool outlinesPending_ = false;
  int dragPane_ = -1;
  double dragAngle_ = 0;
};

}  // namespace ui
