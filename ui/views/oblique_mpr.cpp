#include "ui/views/oblique_mpr.h"

#include <QAction>
#include <QMouseEvent>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <cmath>

#include <vtkActor.h>
#include <vtkRenderer.h>

#include "render/mpr_outlines.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"

namespace ui {
namespace {

using core::Vec3;
using render::MprPane;

constexpr double kHandleGrabPx = 9;  // a press this close to a handle grabs it

render::PatientPlane patientPlane(size_t pane) { return static_cast<render::PatientPlane>(pane); }

// The two other panes, in index order: their cuts are this pane's crosshair lines.
std::array<size_t, 2> others(size_t pane) {
  return pane == 0 ? std::array<size_t, 2>{1, 2} : (pane == 1 ? std::array<size_t, 2>{0, 2} : std::array<size_t, 2>{0, 1});
}

}  // namespace

ObliqueMpr::ObliqueMpr(std::array<MprView*, 3> panes, DvrView* dvr, QObject* parent)
    : QObject(parent), panes_(panes), dvr_(dvr), outlines_(std::make_unique<render::MprOutlines>()) {
  outlines_->setShown(false);
  dvr_->renderer()->AddViewProp(outlines_->prop());
  resetAction_ = new QAction("Reset &Oblique Planes", this);
  resetAction_->setShortcut(QKeySequence("Ctrl+Shift+R"));
  resetAction_->setToolTip("Return the MPR panes to the patient axial, coronal and sagittal planes (Ctrl+Shift+R)");
  connect(resetAction_, &QAction::triggered, this, &ObliqueMpr::reset);
  outlinesAction_ = new QAction("Show MPR &Planes in 3D", this);
  outlinesAction_->setCheckable(true);
  outlinesAction_->setShortcut(QKeySequence("O"));
  outlinesAction_->setToolTip("Outline where the three MPR planes cut the volume in the 3D view (O)");
  connect(outlinesAction_, &QAction::toggled, this, [this](bool shown) {
    outlines_->setShown(shown);
    updateOutlines();
  });
  for (size_t p = 0; p < 3; ++p) {
    panes_[p]->setRotationHandlesShown(true);
    panes_[p]->vtkWidget()->installEventFilter(this);
    connect(panes_[p], &MprView::planeChanged, this, &ObliqueMpr::scheduleOutlines);
  }
  apply();
}

ObliqueMpr::~ObliqueMpr() = default;

void ObliqueMpr::rotate(MprPane pane, double degrees) {
  frame_.rotate(pane, degrees);
  apply();
  emit rotated();
}

void ObliqueMpr::reset() {
  frame_.reset();
  apply();
  emit rotated();
}

void ObliqueMpr::setFrame(const render::ObliqueFrame& frame) {
  if (frame == frame_) return;
  frame_ = frame;
  apply();
  scheduleOutlines();
}

void ObliqueMpr::apply() {
  for (size_t p = 0; p < 3; ++p) {
    const auto pane = static_cast<MprPane>(p);
    const Vec3 n = frame_.normal(pane), up = frame_.up(pane);
    panes_[p]->setFrame({cross(n, up), up, -1.0 * n});
    std::array<render::CrossLine, 2> lines;
    const auto o = others(p);
    for (size_t k = 0; k < 2; ++k)
      lines[k] = {frame_.lineDirection(pane, static_cast<MprPane>(o[k])), render::planeColour(patientPlane(o[k]))};
    panes_[p]->setCrossLines(lines);
  }
}

// The 3D view renders synchronously (a full DVR frame): one outline update per event-loop
// turn, however many planes moved in it (a drag turns two, a click moves three).
void ObliqueMpr::scheduleOutlines() {
  if (!outlines_->shown() || outlinesPending_) return;
  outlinesPending_ = true;
  QTimer::singleShot(0, this, [this] {
    outlinesPending_ = false;
    updateOutlines();
  });
}

void ObliqueMpr::updateOutlines() {
  if (!outlines_->shown()) {
    dvr_->render();  // hidden: gone from the 3D view at once, not at its next camera change
    return;
  }
  if (!panes_[0]->hasVolume()) return;
  std::vector<render::OutlinedPlane> planes;
  for (size_t p = 0; p < 3; ++p)
    planes.push_back({panes_[p]->crosshair(), panes_[p]->frame().towardsViewerLps, render::planeColour(patientPlane(p))});
  outlines_->setPlanes(panes_[0]->grid(), planes);
  dvr_->render();
}

bool ObliqueMpr::outlinesShown() const { return outlines_->shown(); }
int ObliqueMpr::outlineCount() const { return outlines_->outlineCount(); }

QPointF ObliqueMpr::handlePosition(MprPane pane, int handle) const {
  MprView* view = panes_[static_cast<size_t>(pane)];
  const render::PlaneAxes axes = view->frame();
  const Vec3 d = view->crossLines()[handle < 2 ? 0 : 1].directionLps;
  // Screen direction of the line: right is +x, up is -y in widget pixels.
  const QPointF screen(dot(d, axes.rightLps), -dot(d, axes.upLps));
  const double length = std::hypot(screen.x(), screen.y());
  const double side = handle % 2 == 0 ? 1.0 : -1.0;
  return view->lpsToWidget(view->crosshair()) + (side * render::kRotationHandleOffsetPx / length) * screen;
}

int ObliqueMpr::handleAt(MprPane pane, const QPointF& pos) const {
  if (!panes_[static_cast<size_t>(pane)]->hasVolume()) return -1;
  for (int h = 0; h < 4; ++h) {
    const QPointF d = handlePosition(pane, h) - pos;
    if (std::hypot(d.x(), d.y()) <= kHandleGrabPx) return h;
  }
  return -1;
}

double ObliqueMpr::angleAt(MprPane pane, const QPointF& pos) const {
  MprView* view = panes_[static_cast<size_t>(pane)];
  const QPointF d = pos - view->lpsToWidget(view->crosshair());
  return std::atan2(-d.y(), d.x()) * 180.0 / M_PI;  // widget y runs down
}

bool ObliqueMpr::eventFilter(QObject* watched, QEvent* event) {
  size_t p = 0;
  while (p < 3 && panes_[p]->vtkWidget() != watched) ++p;
  if (p == 3) return QObject::eventFilter(watched, event);
  const auto pane = static_cast<MprPane>(p);
  const auto type = event->type();
  if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove && type != QEvent::MouseButtonRelease) return false;
  auto* mouse = static_cast<QMouseEvent*>(event);
  const QPointF pos = mouse->localPos();
  if (type == QEvent::MouseButtonPress) {
    if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier || handleAt(pane, pos) < 0) return false;
    dragPane_ = static_cast<int>(p);
    dragAngle_ = angleAt(pane, pos);
    // The two turning panes reslice at half resolution while the handle is held.
    for (size_t q = 0; q < 3; ++q)
      if (q != p) panes_[q]->setDraft(true);
    emit dragStarted();
    return true;  // the pane must not start window/level
  }
  if (dragPane_ != static_cast<int>(p)) {
    if (type == QEvent::MouseMove && mouse->buttons() == Qt::NoButton) {
      QWidget* w = panes_[p]->vtkWidget();
      if (handleAt(pane, pos) >= 0) w->setCursor(Qt::OpenHandCursor);
      else w->unsetCursor();
    }
    return false;
  }
  if (type == QEvent::MouseButtonRelease) {
    dragPane_ = -1;
    for (MprView* view : panes_) view->setDraft(false);
    emit dragFinished();
    return true;
  }
  const double angle = angleAt(pane, pos);
  double delta = angle - dragAngle_;
  if (delta > 180) delta -= 360;
  if (delta < -180) delta += 360;
  dragAngle_ = angle;
  if (delta != 0) rotate(pane, delta);
  return true;
}

}  // namespace ui
