#include "ui/dvr_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>
#include <cmath>

#include <vtkAnnotatedCubeActor.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkRenderWindowInteractor.h>

#include "ui/pick_camera.h"

namespace ui {

namespace {
// Mouse travel (logical pixels) below which a press and release count as a click, not a
// rotation: about what a steady hand moves during a click.
constexpr int kClickSlopPx = 4;
// While the camera is being dragged the DVR casts one ray per 2x2 pixels (a quarter of the
// work; llvmpipe needs it). A pick only follows a click without drag, after the full-quality
// still render, so what is picked is always what the still image shows.
constexpr float kInteractiveImageSampleDistance = 2.0f;

vtkSmartPointer<vtkOrientationMarkerWidget> makeOrientationCube(vtkRenderWindowInteractor* interactor) {
  // Faces named by the patient direction they face (LPS: +x left, +y posterior, +z superior).
  auto cube = vtkSmartPointer<vtkAnnotatedCubeActor>::New();
  cube->SetXPlusFaceText("L");
  cube->SetXMinusFaceText("R");
  cube->SetYPlusFaceText("P");
  cube->SetYMinusFaceText("A");
  cube->SetZPlusFaceText("S");
  cube->SetZMinusFaceText("I");
  cube->SetFaceTextScale(0.65);
  cube->GetCubeProperty()->SetColor(0.25, 0.3, 0.4);
  cube->GetTextEdgesProperty()->SetColor(0.9, 0.9, 0.9);
  auto widget = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
  widget->SetOrientationMarker(cube);
  widget->SetInteractor(interactor);
  widget->SetViewport(0.0, 0.0, 0.16, 0.16);
  widget->SetEnabled(1);
  widget->InteractiveOff();
  return widget;
}
}  // namespace

DvrView::DvrView(QWidget* parent) : QWidget(parent) {
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.06, 0.06, 0.08);
  renderer_->SetBackground2(0.18, 0.2, 0.26);
  renderer_->GradientBackgroundOn();
  window_->AddRenderer(renderer_);
  vtkWidget_ = new QVTKOpenGLNativeWidget(this);
  vtkWidget_->setRenderWindow(window_);
  vtkWidget_->setFocusPolicy(Qt::StrongFocus);
  vtkWidget_->installEventFilter(this);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  window_->GetInteractor()->SetInteractorStyle(style);
  style->AddObserver(vtkCommand::StartInteractionEvent, this, &DvrView::onInteraction);
  style->AddObserver(vtkCommand::EndInteractionEvent, this, &DvrView::onInteraction);
  cube_ = makeOrientationCube(window_->GetInteractor());
  renderer_->AddViewProp(slice_.prop());
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(vtkWidget_);
}

DvrView::~DvrView() = default;

void DvrView::setStudy(std::shared_ptr<const Study> study) {
  if (dvr_) renderer_->RemoveViewProp(dvr_->volume);
  dvr_.reset();
  study_ = std::move(study);
  if (!study_) return;
  dvr_ = makeDvr(study_->data, study_->scene);
  renderer_->AddViewProp(dvr_->volume);
  slice_.setVolume(study_->data);
  resetCamera();
}

void DvrView::clearStudy() { setStudy(nullptr); }

void DvrView::applyScene(const picking::Scene& scene) {
  if (dvr_ && study_) configureDvr(*dvr_, study_->data, scene);
  render();
}

void DvrView::resetCamera() {
  if (!study_) return;
  const core::Grid& g = study_->data.volume->grid;
  const std::array<double, 6> b = g.boundsLps();
  const core::Vec3 c = g.centreLps();
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(c.x, c.y, c.z);
  camera->SetPosition(c.x, c.y - 1000.0, c.z);  // anterior of the patient (-y in LPS)
  camera->SetViewUp(0, 0, 1);                    // superior up
  camera->SetViewAngle(30);
  renderer_->ResetCamera(b.data());
  // ResetCamera fits the bounding sphere; come a little closer so the anatomy fills the pane.
  camera->Dolly(1.25);
  renderer_->ResetCameraClippingRange(b.data());
  render();
}

void DvrView::setVolumeShown(bool shown) {
  if (dvr_) dvr_->volume->SetVisibility(shown ? 1 : 0);
  render();
}

bool DvrView::volumeShown() const { return dvr_ && dvr_->volume->GetVisibility() != 0; }

void DvrView::showSlice(const core::Vec3& pointLps, const core::Vec3& normalLps) {
  if (!study_) return;
  slice_.setPlane(pointLps, normalLps);
  slice_.setShown(true);
  render();
}

void DvrView::moveSliceTo(const core::Vec3& pointLps) {
  if (!slice_.shown()) return;
  slice_.setPlane(pointLps, slice_.normalLps());
  render();
}

void DvrView::hideSlice() {
  slice_.setShown(false);
  render();
}

void DvrView::setSliceWindowLevel(double window, double level) {
  slice_.setWindowLevel(window, level);
  if (slice_.shown()) render();
}

core::Vec3 DvrView::viewDirection() const {
  double d[3];
  renderer_->GetActiveCamera()->GetDirectionOfProjection(d);
  return core::normalized({d[0], d[1], d[2]});
}

bool DvrView::rayAt(const QPointF& logicalPos, picking::Ray& ray) const {
  return rayForClick(renderer_, vtkWidget_->devicePixelRatioF(), logicalPos.x(), logicalPos.y(), ray);
}

void DvrView::render() {
  if (study_) {
    const std::array<double, 6> b = study_->data.volume->grid.boundsLps();
    renderer_->ResetCameraClippingRange(b.data());
  }
  window_->Render();
}

void DvrView::onInteraction(vtkObject*, unsigned long event, void*) {
  if (!dvr_) return;
  const bool interacting = event == vtkCommand::StartInteractionEvent;
  dvr_->mapper->SetImageSampleDistance(interacting ? kInteractiveImageSampleDistance : 1.0f);
  if (!interacting) render();
}

double DvrView::lastRenderSeconds() const { return renderer_->GetLastRenderTimeInSeconds(); }

double DvrView::mmPerLogicalPixel() const {
  vtkCamera* camera = renderer_->GetActiveCamera();
  const double heightPx = std::max(1, vtkWidget_->height());
  if (camera->GetParallelProjection()) return 2.0 * camera->GetParallelScale() / heightPx;
  const double halfAngle = camera->GetViewAngle() * M_PI / 360.0;
  return 2.0 * camera->GetDistance() * std::tan(halfAngle) / heightPx;
}

void DvrView::stepSlice(double slices) {
  if (!study_ || !slice_.shown()) return;
  slice_.moveAlongNormal(slices * study_->minSpacingMm);
  render();
  emit sliceMoved(slice_.pointLps());
}

bool DvrView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != vtkWidget_) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
      return handleMouse(event);
    case QEvent::Wheel: {
      if (!slice_.shown()) return false;  // the camera zooms
      const auto* wheel = static_cast<QWheelEvent*>(event);
      const int notches = wheel->angleDelta().y() / 120;
      if (notches != 0) stepSlice(notches);
      return true;
    }
    case QEvent::KeyPress:
      return handleKey(event);
    default:
      return false;
  }
}

bool DvrView::handleMouse(QEvent* event) {
  auto* mouse = static_cast<QMouseEvent*>(event);
  switch (event->type()) {
    case QEvent::MouseButtonDblClick:
      if (mouse->button() != Qt::LeftButton) return false;
      ignoreRelease_ = true;
      pressed_ = false;
      emit maximiseToggled();
      return true;
    case QEvent::MouseButtonPress:
      if (mouse->button() != Qt::LeftButton) return false;
      pressed_ = true;
      dragged_ = false;
      pressPos_ = lastPos_ = mouse->pos();
      draggingSlice_ = (mouse->modifiers() & Qt::ShiftModifier) && slice_.shown();
      return draggingSlice_;  // VTK must not start panning while the slice is dragged
    case QEvent::MouseMove: {
      if (!pressed_) return false;
      if ((mouse->pos() - pressPos_).manhattanLength() > kClickSlopPx) dragged_ = true;
      if (!draggingSlice_) return false;
      // Dragging up pushes the slice away from the viewer, at the focal plane's scale.
      const double dyPx = lastPos_.y() - mouse->pos().y();
      lastPos_ = mouse->pos();
      if (dyPx != 0 && study_) {
        slice_.moveAlongNormal(dyPx * mmPerLogicalPixel());
        render();
        emit sliceMoved(slice_.pointLps());
      }
      return true;
    }
    case QEvent::MouseButtonRelease: {
      if (mouse->button() != Qt::LeftButton) return false;
      const bool wasSliceDrag = draggingSlice_;
      const bool click = pressed_ && !dragged_ && !ignoreRelease_;
      pressed_ = draggingSlice_ = ignoreRelease_ = false;
      if (click) emit clicked(mouse->localPos());
      return wasSliceDrag;
    }
    default:
      return false;
  }
}

bool DvrView::handleKey(QEvent* event) {
  const auto* key = static_cast<QKeyEvent*>(event);
  switch (key->key()) {
    case Qt::Key_PageUp: stepSlice(key->modifiers() & Qt::ShiftModifier ? 10 : 1); return true;
    case Qt::Key_PageDown: stepSlice(key->modifiers() & Qt::ShiftModifier ? -10 : -1); return true;
    case Qt::Key_Up: stepSlice(1); return true;
    case Qt::Key_Down: stepSlice(-1); return true;
    case Qt::Key_R: resetCamera(); return true;
    default:
      // VTK's own keys (wireframe, stereo, quit...) make no sense here; swallow them.
      return true;
  }
}

}  // namespace ui
