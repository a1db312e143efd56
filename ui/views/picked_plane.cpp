#include "ui/views/picked_plane.h"

#include <cmath>

#include "render/pick_slab.h"
#include "render/view_slice.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"

namespace ui {

PickedPlane::PickedPlane(MprView* pane, DvrView* dvr, std::array<MprView*, 3> patientPanes, QObject* parent)
    : QObject(parent), pane_(pane), dvr_(dvr), patientPanes_(patientPanes) {
  // The patient panes may turn (double-oblique): the cuts turn with them.
  for (MprView* m : patientPanes_) connect(m, &MprView::planeChanged, this, &PickedPlane::updateCrossLines);
  const auto moved = [this](const core::Vec3& p) {
    dvr_->moveSliceTo(p);
    emit crosshairMoved(p);
  };
  connect(pane_, &MprView::crosshairMoved, this, moved);
  // One plane, one slab: the 3D view's slice is as thick as the pane.
  connect(pane_, &MprView::slabChanged, this, [this] { dvr_->setSliceSlab(pane_->slab()); });
  connect(pane_, &MprView::sliceChanged, this, moved);
}

void PickedPlane::follow() {
  const render::SlicePlane& plane = dvr_->slice().plane();
  pane_->setFrame({plane.rightLps, plane.upLps, -1.0 * plane.normalLps});
  updateCrossLines();
  pane_->setCrosshair(plane.centreLps);
}

void PickedPlane::updateCrossLines() {
  const core::Vec3 n = pane_->frame().towardsViewerLps;
  // Drop the patient pane most nearly parallel to this one: its cut is ill-defined.
  size_t parallel = 0;
  for (size_t p = 1; p < 3; ++p)
    if (std::abs(dot(n, patientPanes_[p]->frame().towardsViewerLps)) >
        std::abs(dot(n, patientPanes_[parallel]->frame().towardsViewerLps)))
      parallel = p;
  std::array<render::CrossLine, 2> lines;
  size_t k = 0;
  for (size_t p = 0; p < 3; ++p) {
    if (p == parallel) continue;
    lines[k++] = {normalized(cross(n, patientPanes_[p]->frame().towardsViewerLps)),
                  render::planeColour(static_cast<render::PatientPlane>(p))};
  }
  pane_->setCrossLines(lines);
}

bool PickedPlane::slabFromPick(const picking::PickResult& wysiwyp, QString* why) {
  if (!wysiwyp.hit) {
    if (why) *why = "slab from pick needs a WYSIWYP hit: click something visible in the 3D view first";
    return false;
  }
  if (!dvr_->slice().shown()) {
    if (why) *why = "no picked plane is shown";
    return false;
  }
  const render::PlaneSlab slab = render::slabFromPick(dvr_->slice().plane(), wysiwyp, pane_->slab().mode);
  dvr_->showSlice(slab.plane);
  pane_->setSlab(slab.slab);  // before follow(), whose planeChanged refreshes the Slab dock
  follow();
  emit crosshairMoved(slab.plane.centreLps);
  return true;
}

}  // namespace ui
