#include "ui/curve_editor.h"

#include <QMouseEvent>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>
#include <algorithm>
#include <stdexcept>

#include "markups/curve_markup.h"
#include "render/curve_overlay.h"
#include "ui/dvr_view.h"
#include "ui/mpr_view.h"
#include "ui/open_series.h"
#include "ui/pane_grab.h"

namespace ui {

using core::Vec3;

namespace {
Vec3 towardsViewer(const MprView& pane) {
  vtkMatrix4x4* m = pane.sliceToLps();  // its third column is the plane's normal, towards the viewer
  return {m->GetElement(0, 2), m->GetElement(1, 2), m->GetElement(2, 2)};
}
}  // namespace

CurveEditor::CurveEditor(DvrView* dvr, std::array<MprView*, 3> mpr, QObject* parent)
    : QObject(parent), dvr_(dvr), mpr_(mpr) {
  dvrOverlay_ = std::make_unique<render::CurveOverlay>(dvr_->renderer(), render::CurveOverlay::Style::Volume);
  for (int i = 0; i < 3; ++i) {
    mprOverlays_[i] = std::make_unique<render::CurveOverlay>(mpr_[i]->renderer(), render::CurveOverlay::Style::Slice);
    connect(mpr_[i], &MprView::planeChanged, this, [this, i] { redrawPane(i); });
    mpr_[i]->vtkWidget()->installEventFilter(this);
  }
}

CurveEditor::~CurveEditor() = default;

void CurveEditor::setSeries(std::shared_ptr<const OpenSeries> series) {
  series_ = std::move(series);
  const double s = series_ ? series_->minSpacingMm : 1.0;
  // Sized to the voxels: thin enough not to hide a small vessel, big enough to grab.
  dvrOverlay_->setSizes(0.4 * s, std::max(1.0, 1.2 * s));
  for (auto& o : mprOverlays_) o->setSizes(0.4 * s, std::max(1.0, 1.0 * s));
  clear();
}

void CurveEditor::setTracedCurve(const picking::Polyline& curve) {
  setControlPoints(picking::resample(curve, kControlSpacingMm));
}

void CurveEditor::setControlPoints(const picking::Polyline& points) {
  points_ = points.size() >= 2 ? points : picking::Polyline{};
  dragPane_ = nullptr;
  dragIndex_ = -1;
  redraw();
  emit curveChanged();
}

void CurveEditor::clear() { setControlPoints({}); }

bool CurveEditor::save(const QString& path, QString* error) const {
  try {
    if (!hasCurve()) throw std::runtime_error("no curve to save: trace one in the 3D view first");
    markups::writeCurveMarkup(path.toStdString(), {"Trace", points_});
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool CurveEditor::open(const QString& path, QString* error) {
  try {
    const markups::CurveMarkup curve = markups::readCurveMarkup(path.toStdString());
    setControlPoints(curve.pointsLps);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void CurveEditor::redraw() {
  dvrOverlay_->setCurve(points_, points_);
  for (int i = 0; i < 3; ++i) {
    mprOverlays_[i]->setCurve(points_, points_);
    redrawPane(i);
  }
  dvr_->render();
}

void CurveEditor::redrawPane(int i) {
  MprView* pane = mpr_[i];
  if (!pane->hasVolume()) return;
  mprOverlays_[i]->setHighlighted(pane == dragPane_ ? dragIndex_ : -1);
  mprOverlays_[i]->setPlane(pane->crosshair(), towardsViewer(*pane), kSlabHalfMm);
  pane->vtkWidget()->renderWindow()->Render();
}

int CurveEditor::controlPointAt(MprView* pane, const QPoint& widgetPos) const {
  const int i = static_cast<int>(std::find(mpr_.begin(), mpr_.end(), pane) - mpr_.begin());
  if (i >= 3 || !hasCurve() || !pane->hasVolume()) return -1;
  const std::vector<int>& shown = mprOverlays_[i]->shownControlPoints();
  std::vector<Vec3> points;
  for (int k : shown) points.push_back(points_[k]);
  const int j = pointNear(*pane, widgetPos, points, kGrabPx);
  return j < 0 ? -1 : shown[j];
}

void CurveEditor::moveControlPoint(int index, const Vec3& lps) {
  if (index < 0 || index >= static_cast<int>(points_.size())) return;
  points_[index] = lps;
  // The 3D view is redrawn when the drag ends: a full-quality DVR frame per mouse move would
  // make the drag lag (seconds on llvmpipe, docs/performance.md); the MPR panes are cheap.
  dvrOverlay_->setCurve(points_, points_);
  for (int i = 0; i < 3; ++i) {
    mprOverlays_[i]->setCurve(points_, points_);
    redrawPane(i);
  }
  emit curveChanged();
}

MprView* CurveEditor::paneOf(QObject* widget) const {
  for (MprView* m : mpr_)
    if (m->vtkWidget() == widget) return m;
  return nullptr;
}

bool CurveEditor::eventFilter(QObject* watched, QEvent* event) {
  MprView* pane = paneOf(watched);
  if (!pane) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() != Qt::LeftButton || e->modifiers() != Qt::NoModifier) return false;
      const int k = controlPointAt(pane, e->pos());
      if (k < 0) return false;  // the pane's own left-drag (window/level) or click
      dragPane_ = pane;
      dragIndex_ = k;
      redraw();  // highlights the grabbed point; it moves with the first mouse move
      return true;
    }
    case QEvent::MouseMove:
      if (dragPane_ != pane) return false;
      moveControlPoint(dragIndex_, pane->widgetToLps(static_cast<QMouseEvent*>(event)->pos()));
      return true;
    case QEvent::MouseButtonRelease:
      if (dragPane_ != pane) return false;
      dragPane_ = nullptr;
      dragIndex_ = -1;
      redraw();
      return true;
    default:
      return false;
  }
}

}  // namespace ui
