#include "ui/trace/curve_editor.h"

#include <QMouseEvent>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "markups/curve_markup.h"
#include "render/curve_overlay.h"
#include "ui/document/study_document.h"
#include "ui/loading/open_series.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"
#include "ui/views/pane_grab.h"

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
    // The pane renders itself for a plane change (once per event-loop turn): only the cut moves.
    connect(mpr_[i], &MprView::planeChanged, this, [this, i] { cutPane(i); });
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
  forceRedraw_ = true;  // the overlays belong to the new series' panes
  syncFromDocument();
}

void CurveEditor::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) connect(document_, &StudyDocument::changed, this, &CurveEditor::syncFromDocument);
  forceRedraw_ = true;
  syncFromDocument();
}

std::string CurveEditor::frameOfReference() const {
  return series_ ? series_->data.volume->identity.frameOfReferenceUid : std::string();
}

void CurveEditor::syncFromDocument() {
  picking::Polyline shown;
  if (document_ && series_) {
    const DocumentState& s = document_->state();
    // A curve placed on a series in another Frame of Reference is not drawn on this one.
    if (s.curve.size() >= 2 && (s.curveFrameOfReference.empty() || s.curveFrameOfReference == frameOfReference()))
      shown = s.curve;
  }
  const bool live = document_ && document_->inGesture() && dragPane_;
  // Most steps of the document are not the curve's: they must not cost a 3D frame here.
  if (samePoints(shown, points_) && !forceRedraw_) return;
  forceRedraw_ = false;
  points_ = std::move(shown);
  if (!live) {
    dragPane_ = nullptr;
    dragIndex_ = -1;
    removeIndex_ = -1;
    redraw();
  } else {
    // The 3D view is redrawn when the drag ends: a full-quality DVR frame per mouse move would
    // make the drag lag (seconds on llvmpipe, docs/performance.md); the MPR panes are cheap.
    dvrOverlay_->setCurve(points_, points_);
    for (int i = 0; i < 3; ++i) {
      mprOverlays_[i]->setCurve(points_, points_);
      redrawPane(i);
    }
  }
  emit curveChanged();
}

void CurveEditor::commit(const picking::Polyline& points, const QString& what) {
  if (!document_ || !series_) return;
  DocumentState next = document_->state();
  next.curve = points.size() >= 2 ? points : picking::Polyline{};
  next.curveFrameOfReference = next.curve.empty() ? std::string() : frameOfReference();
  if (document_->inGesture()) document_->updateGesture(next);
  else document_->change(next, what);
}

void CurveEditor::setTracedCurve(const picking::Polyline& curve) {
  commit(picking::resample(curve, kControlSpacingMm), "Trace Curve");
}

void CurveEditor::setControlPoints(const picking::Polyline& points) { commit(points, "Set Curve"); }

void CurveEditor::clear() { commit({}, "Clear Curve"); }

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

bool CurveEditor::cutPane(int i) {
  MprView* pane = mpr_[i];
  if (!pane->hasVolume()) return false;
  mprOverlays_[i]->setHighlighted(pane == dragPane_ ? dragIndex_ : -1);
  mprOverlays_[i]->setPlane(pane->crosshair(), towardsViewer(*pane), kSlabHalfMm);
  return true;
}

void CurveEditor::redrawPane(int i) {
  if (cutPane(i)) mpr_[i]->vtkWidget()->renderWindow()->Render();
}

int CurveEditor::paneIndex(const MprView* pane) const {
  const int i = static_cast<int>(std::find(mpr_.begin(), mpr_.end(), pane) - mpr_.begin());
  return i < 3 && hasCurve() && pane->hasVolume() ? i : -1;
}

int CurveEditor::controlPointAt(MprView* pane, const QPoint& widgetPos) const {
  const int i = paneIndex(pane);
  if (i < 0) return -1;
  const std::vector<int>& shown = mprOverlays_[i]->shownControlPoints();
  std::vector<Vec3> points;
  for (int k : shown) points.push_back(points_[k]);
  const int j = pointNear(*pane, widgetPos, points, kGrabPx);
  return j < 0 ? -1 : shown[j];
}

CurveEditor::SegmentHit CurveEditor::nearestShownSegment(const MprView& pane, const QPoint& widgetPos) const {
  SegmentHit best;
  const Vec3 planePoint = pane.crosshair(), n = towardsViewer(pane);
  const QPointF at(widgetPos);
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    double t0 = 0, t1 = 1;
    if (!render::segmentInSlab(points_[i], points_[i + 1], planePoint, n, kSlabHalfMm, &t0, &t1)) continue;
    // On screen, as ui/views/pane_grab measures; the pane's parallel camera keeps the parameter along the segment.
    const QPointF a = pane.lpsToWidget(points_[i]), ab = pane.lpsToWidget(points_[i + 1]) - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t = std::clamp(len2 > 0 ? QPointF::dotProduct(at - a, ab) / len2 : t0, t0, t1);
    const QPointF d = a + t * ab - at;
    const double px = std::hypot(d.x(), d.y());
    if (best.segment < 0 || px < best.px) best = {static_cast<int>(i), t, px};
  }
  return best;
}

bool CurveEditor::pointToAdd(MprView* pane, const QPoint& widgetPos, int* index, Vec3* lps) const {
  if (paneIndex(pane) < 0) return false;
  const SegmentHit hit = nearestShownSegment(*pane, widgetPos);
  if (hit.segment < 0) return false;
  const int last = static_cast<int>(points_.size()) - 1;
  const bool atFirst = hit.segment == 0 && hit.t == 0, atLast = hit.segment == last - 1 && hit.t == 1;
  if (!atFirst && !atLast) {
    if (hit.px > kGrabPx) return false;
    *index = hit.segment + 1;
    *lps = points_[hit.segment] + hit.t * (points_[hit.segment + 1] - points_[hit.segment]);  // on it, in LPS
    return true;
  }
  if (hit.px <= kGrabPx || hit.px > kExtendPx) return false;  // on the end point itself: a grab
  *index = atFirst ? 0 : last + 1;
  *lps = pane->widgetToLps(widgetPos);  // on the slice plane
  return true;
}

int CurveEditor::addPointAt(MprView* pane, const QPoint& widgetPos) {
  int index = -1;
  Vec3 lps;
  return pointToAdd(pane, widgetPos, &index, &lps) ? insertPoint(index, lps) : -1;
}

int CurveEditor::insertPoint(int index, const Vec3& lps) {
  picking::Polyline next = points_;
  next.insert(next.begin() + index, lps);
  commit(next, "Add Curve Point");
  emit message(QString("Curve point %1 added: %2 points").arg(index + 1).arg(points_.size()), 3000);
  return index;
}

bool CurveEditor::removeControlPoint(int index) {
  if (index < 0 || index >= static_cast<int>(points_.size())) return false;
  if (points_.size() <= 2) {
    emit message("A curve keeps at least two points: Trace > Clear Curve removes it", 5000);
    return false;
  }
  picking::Polyline next = points_;
  next.erase(next.begin() + index);
  commit(next, "Remove Curve Point");
  emit message(QString("Curve point %1 removed: %2 points").arg(index + 1).arg(points_.size()), 3000);
  return true;
}

void CurveEditor::moveControlPoint(int index, const Vec3& lps) {
  if (index < 0 || index >= static_cast<int>(points_.size())) return;
  picking::Polyline next = points_;
  next[index] = lps;
  commit(next, "Move Curve Point");
}

MprView* CurveEditor::paneOf(QObject* widget) const {
  for (MprView* m : mpr_)
    if (m->vtkWidget() == widget) return m;
  return nullptr;
}

bool CurveEditor::pressLeft(MprView* pane, const QMouseEvent& e) {
  const bool shift = e.modifiers() == Qt::ShiftModifier;
  if (e.modifiers() != Qt::NoModifier && !shift) return false;
  int k = controlPointAt(pane, e.pos());
  const bool grabbed = k >= 0;
  int index = -1;
  Vec3 lps;
  if (!grabbed && !(shift && pointToAdd(pane, e.pos(), &index, &lps))) return false;  // the pane's own gesture
  // Adding a point and dragging it on, or dragging a point, is one step of the document.
  document_->beginGesture();
  dragPane_ = pane;
  if (!grabbed) k = insertPoint(index, lps);  // drawn in 3D already
  dragIndex_ = k;
  // Highlights the grabbed point; it moves with the first mouse move.
  if (grabbed) redraw();
  else
    for (int i = 0; i < 3; ++i) redrawPane(i);
  return true;
}

void CurveEditor::showCursor(MprView* pane, const QMouseEvent& e) const {
  // What a press would do here; another filter's cursor (the oblique handles') is left alone.
  QWidget* w = pane->vtkWidget();
  const bool shift = e.modifiers() == Qt::ShiftModifier;
  int index = -1;
  Vec3 lps;
  if ((shift || e.modifiers() == Qt::NoModifier) && controlPointAt(pane, e.pos()) >= 0) w->setCursor(Qt::SizeAllCursor);
  else if (shift && pointToAdd(pane, e.pos(), &index, &lps)) w->setCursor(Qt::CrossCursor);
  else if (w->cursor().shape() == Qt::SizeAllCursor || w->cursor().shape() == Qt::CrossCursor) w->unsetCursor();
}

bool CurveEditor::eventFilter(QObject* watched, QEvent* event) {
  MprView* pane = paneOf(watched);
  if (!pane) return false;
  const auto* e = static_cast<QMouseEvent*>(event);
  switch (event->type()) {
    case QEvent::MouseButtonPress:
      if (e->button() == Qt::RightButton) {
        // Not taken: a right-drag stays the pane's zoom; a click on a point removes it.
        removePane_ = pane;
        removeIndex_ = e->modifiers() == Qt::NoModifier ? controlPointAt(pane, e->pos()) : -1;
        removePressPos_ = e->pos();
        return false;
      }
      return e->button() == Qt::LeftButton && pressLeft(pane, *e);
    case QEvent::MouseMove:
      if (removePane_ == pane && (e->pos() - removePressPos_).manhattanLength() > MprView::kClickSlopPx) removeIndex_ = -1;
      if (dragPane_ != pane) {
        if (e->buttons() == Qt::NoButton) showCursor(pane, *e);
        return false;
      }
      moveControlPoint(dragIndex_, pane->widgetToLps(e->pos()));
      return true;
    case QEvent::MouseButtonRelease:
      if (e->button() == Qt::RightButton && removePane_ == pane) {
        if (removeIndex_ >= 0 && (e->pos() - removePressPos_).manhattanLength() <= MprView::kClickSlopPx)
          removeControlPoint(removeIndex_);
        removePane_ = nullptr;
        removeIndex_ = -1;
        return false;  // the pane ends its right-drag
      }
      if (dragPane_ != pane) return false;
      dragPane_ = nullptr;
      dragIndex_ = -1;
      if (document_) document_->endGesture("Edit Curve");
      redraw();
      return true;
    default:
      return false;
  }
}

}  // namespace ui
