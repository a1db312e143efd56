#include "ui/pick/click_to_slice.h"

#include <stdexcept>
#include <string>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "render/pick_camera.h"
#include "render/pick_slab.h"
#include "ui/document/study_document.h"
#include "ui/loading/open_series.h"
#include "ui/measure/profile_plot.h"
#include "ui/pick/pick_method_choice.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"

namespace ui {

ClickToSlice::ClickToSlice(DvrView* dvr, std::array<MprView*, 3> mpr, ProfilePlot* profile,
                           const PickMethodChoice* choice, QObject* parent)
    : QObject(parent), dvr_(dvr), mpr_(mpr), profile_(profile), choice_(choice) {}

void ClickToSlice::setSeries(std::shared_ptr<const OpenSeries> series) {
  series_ = std::move(series);
  lastPick_.reset();
  profile_->clear();
}

void ClickToSlice::setDocument(StudyDocument* document) { document_ = document; }

namespace {
bool onFrame(const markups::Point& p, const std::string& frameOfReference) {
  return p.frameOfReferenceUid.empty() || p.frameOfReferenceUid == frameOfReference;
}
}  // namespace

std::vector<markups::Point> ClickToSlice::picks() const {
  std::vector<markups::Point> out;
  if (!document_ || !series_) return out;
  for (const markups::Point& p : document_->state().picks)
    if (onFrame(p, series_->data.volume->identity.frameOfReferenceUid)) out.push_back(p);
  return out;
}

std::vector<PickHow> ClickToSlice::picksHow() const {
  std::vector<PickHow> out;
  if (!document_ || !series_) return out;
  const DocumentState& s = document_->state();
  for (size_t i = 0; i < s.picks.size(); ++i)
    if (onFrame(s.picks[i], series_->data.volume->identity.frameOfReferenceUid))
      out.push_back(i < s.picksHow.size() ? s.picksHow[i] : PickHow{"imported", "file"});
  return out;
}

void ClickToSlice::clearPicks() {
  if (!document_) return;
  DocumentState next = document_->state();
  next.picks.clear();
  next.picksHow.clear();
  document_->change(next, "Clear Picks");
}

void ClickToSlice::click(const QPointF& logicalPos) {
  if (!series_) return;
  picking::Ray ray;
  if (!dvr_->rayAt(logicalPos, ray)) return;
  const render::ClickSpot spot{logicalPos.x(), logicalPos.y(), render::cameraFrom(dvr_->renderer())};
  const bool sameSpot = lastPick_ && lastPick_->result.hit && render::sameSpot(spot, lastClick_);
  if (!dvr_->volumeShown() || sameSpot) {
    emit volumeShownRequested(!dvr_->volumeShown());
    return;
  }
  PickReport report = pickAllMethods(series_->scene, ray, choice_->method(), choice_->position());
  lastClick_ = spot;
  if (report.wysiwyp.profile) profile_->setProfile(*report.wysiwyp.profile, report.markers, report.wysiwyp.sEnter);
  else profile_->clear();
  const QString summary = pickSummary(report);
  lastPick_ = std::move(report);
  emit picked(summary);
  if (!lastPick_->result.hit) {
    emit message(summary + " - nothing moved", 6000);
    return;
  }
  const core::Vec3 point = lastPick_->result.positionLps;
  // The picked plane, once: the 3D view shows it and the picked-plane pane reads it from there.
  // What is up on screen stays up (the camera's view-up).
  double up[3];
  dvr_->renderer()->GetActiveCamera()->GetViewUp(up);
  const double pixelMm = series_->minSpacingMm;
  try {
    dvr_->showSlice(render::pickedPlane(lastPick_->result, dvr_->viewDirection(), core::Vec3{up[0], up[1], up[2]}, 512,
                                        512, pixelMm));
  } catch (const std::invalid_argument&) {  // a view-up along the view direction: the default up
    dvr_->showSlice(render::pickedPlane(lastPick_->result, dvr_->viewDirection(), std::nullopt, 512, 512, pixelMm));
  }
  emit slicePlaneShown();
  for (MprView* m : mpr_) m->setCrosshair(point);
  if (!document_) return;
  DocumentState next = document_->state();
  next.picks.push_back({"P-" + std::to_string(next.picks.size() + 1), point, pickDetails(*lastPick_).toStdString(),
                        series_->data.volume->identity.frameOfReferenceUid});
  next.picksHow.resize(next.picks.size() - 1, PickHow{"imported", "file"});
  next.picksHow.push_back({picking::methodName(lastPick_->method),
                           lastPick_->position == picking::Position::Front ? "front" : "centre"});
  document_->change(next, "Pick");
}

}  // namespace ui
