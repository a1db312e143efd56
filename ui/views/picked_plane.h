// The picked plane as a 2D pane (docs/mpr.md, "The picked plane"): after a pick the pane
// shows the plane the 3D view shows through the pick, read from the 3D view's
// render::ViewSlice (one plane geometry for both, never computed twice), at full resolution,
// scrolled along its own normal (the 3D view's slice follows), and "slab from pick": the
// pane's slab set to the last pick's WYSIWYP interval, front to back (render/pick_slab.h).
#pragma once
#include <QObject>
#include <QString>
#include <array>

#include "core/vec3.h"
#include "picking/pick.h"

namespace ui {

class DvrView;
class MprView;

class PickedPlane : public QObject {
  Q_OBJECT
 public:
  // patientPanes: axial, coronal, sagittal; the pane's crosshair lines are its cuts with the
  // two of them it is least parallel to.
  PickedPlane(MprView* pane, DvrView* dvr, std::array<MprView*, 3> patientPanes, QObject* parent);

  // The pane takes the 3D view's slice plane (after a pick, or after it moved).
  void follow();
  // Moves the picked plane to the middle of the pick's front..back interval and makes the
  // pane's slab exactly that thick (the pane's slab mode is kept). False (why says it) when
  // the pick is not a WYSIWYP hit or no picked plane is shown.
  bool slabFromPick(const picking::PickResult& wysiwyp, QString* why);

 signals:
  // The user moved the pane's crosshair or scrolled it, or slab from pick moved the plane:
  // the other panes follow.
  void crosshairMoved(const core::Vec3& lps);

 private:
  void updateCrossLines();
  MprView* pane_;
  DvrView* dvr_;
  std::array<MprView*, 3> patientPanes_;
};

}  // namespace ui
