#include "ui/cuts/crop_box_panes.h"

#include <QMouseEvent>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cmath>

#include "render/crop_box_overlay.h"
#include "ui/document/study_document.h"
#include "ui/loading/open_series.h"
#include "ui/views/mpr_view.h"
#include "ui/views/pane_grab.h"

namespace ui {
namespace {

// Distance in logical pixels from p to the segment a-b.
double toSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const QPointF d = p - (a + t * ab);
  return std::hypot(d.x(), d.y());
}

}  // namespace

CropBoxPanes::CropBoxPanes(std::array<MprView*, 4> panes, QObject* parent) : QObject(parent), panes_(panes) {
  for (size_t i = 0; i < panes_.size(); ++i) {
    overlays_[i] = std::make_unique<render::CropBoxOverlay>(panes_[i]->renderer());
    panes_[i]->vtkWidget()->installEventFilter(this);
    connect(panes_[i], &MprView::planeChanged, this, [this, i] { redraw(i); });
  }
}

CropBoxPanes::~CropBoxPanes() = default;

void CropBoxPanes::setSeries(std::shared_ptr<const OpenSeries> series) {
  series_ = std::move(series);
  dragPane_ = -1;
  drawnBox_.reset();
}

void CropBoxPanes::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  dragPane_ = -1;
  if (document_) connect(document_, &StudyDocument::changed, this, [this] {
      if (box() == drawnBox_) return;  // another edit of the document: nothing to redraw
      redrawAll();
      for (MprView* p : panes_)
        if (p->isVisible()) p->vtkWidget()->renderWindow()->Render();
    });
  redrawAll();
}

std::optional<std::array<double, 6>> CropBoxPanes::box() const {
  if (!series_ || !document_) return std::nullopt;
  const CutsState& cuts = document_->state().cuts;
  // As CutTools applies them: cuts made in another Frame of Reference are not this series'.
  const std::string& f = cuts.frameOfReferenceUid;
  if (!f.empty() && f != series_->data.volume->identity.frameOfReferenceUid) return std::nullopt;
  return cuts.cropIndex;
}

void CropBoxPanes::redraw(size_t pane) {
  MprView* p = panes_[pane];
  const std::optional<std::array<double, 6>> b = box();
  cuts_[pane] = b && p->hasVolume()
                    ? render::cropBoxCut(series_->data.volume->grid, *b, p->crosshair(), p->frame().towardsViewerLps)
                    : render::CropBoxCut{};
  overlays_[pane]->show(cuts_[pane]);
}

void CropBoxPanes::redrawAll() {
  for (size_t i = 0; i < panes_.size(); ++i) redraw(i);
  drawnBox_ = box();
}

std::vector<int> CropBoxPanes::facesAt(int pane, const QPoint& widgetPos) const {
  const render::CropBoxCut& cut = cuts_[size_t(pane)];
  const size_t n = cut.cornersLps.size();
  if (n < 3) return {};
  std::vector<QPointF> screen;
  for (const core::Vec3& c : cut.cornersLps) screen.push_back(panes_[size_t(pane)]->lpsToWidget(c));
  const QPointF p(widgetPos);
  // A corner first (it moves two faces), then the nearest edge.
  int corner = -1, edge = -1;
  double cornerPx = kGrabPx, edgePx = kGrabPx;
  for (size_t i = 0; i < n; ++i) {
    const double dc = std::hypot(screen[i].x() - p.x(), screen[i].y() - p.y());
    if (dc <= cornerPx) {
      cornerPx = dc;
      corner = int(i);
    }
    const double de = toSegment(p, screen[i], screen[(i + 1) % n]);
    if (de <= edgePx) {
      edgePx = de;
      edge = int(i);
    }
  }
  if (corner >= 0) {
    const int before = cut.edgeFace[(size_t(corner) + n - 1) % n], after = cut.edgeFace[size_t(corner)];
    return before == after ? std::vector<int>{after} : std::vector<int>{before, after};
  }
  if (edge >= 0) return {cut.edgeFace[size_t(edge)]};
  return {};
}

void CropBoxPanes::drag(const QPoint& widgetPos) {
  const std::optional<std::array<double, 6>> b = box();
  if (!b || !document_->inGesture()) return;
  DocumentState next = document_->state();
  next.cuts.cropIndex = render::movedFaces(series_->data.volume->grid, *b, dragFaces_,
                                           panes_[size_t(dragPane_)]->widgetToLps(widgetPos));
  if (next.cuts.cropIndex != b) document_->updateGesture(next);
}

bool CropBoxPanes::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove && type != QEvent::MouseButtonRelease)
    return false;
  auto* mouse = static_cast<QMouseEvent*>(event);
  int pane = -1;
  for (size_t i = 0; i < panes_.size(); ++i)
    if (panes_[i]->vtkWidget() == watched) pane = int(i);
  if (pane < 0 || !document_) return false;
  if (type == QEvent::MouseButtonPress) {
    if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier) return false;
    std::vector<int> faces = facesAt(pane, mouse->pos());
    if (faces.empty()) return false;  // the pane's (or another tool's) press
    dragPane_ = pane;
    dragFaces_ = std::move(faces);
    document_->beginGesture();  // the whole drag is one step; a click that moves nothing none
    return true;
  }
  if (pane != dragPane_) return false;
  drag(mouse->pos());
  if (type == QEvent::MouseButtonRelease && mouse->button() == Qt::LeftButton) {
    dragPane_ = -1;
    if (document_->inGesture()) document_->endGesture("Crop Box");
  }
  return true;
}

}  // namespace ui
