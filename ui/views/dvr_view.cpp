#include "ui/views/dvr_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>
#include <algorithm>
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
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "render/corner_texts.h"
#include "render/dvr_config.h"
#include "render/pick_camera.h"
#include "render/view_slice.h"
#include "ui/loading/open_series.h"

namespace ui {

namespace {
// Mouse travel (logical pixels) below which a press and release count as a click, not a
// rotation: about what a steady hand moves during a click.
constexpr int kClickSlopPx = 4;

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

// The VTK side of the pane, kept out of the header so that widget users need no VTK headers.
struct DvrView::Vtk {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkOrientationMarkerWidget> cube;
  std::optional<render::DvrPipeline> dvr;
  render::ViewSlice slice;
  std::array<vtkSmartPointer<vtkTextActor>, 2> corners;  // whose study (top left), which (top right)
  std::array<std::string, 2> cornerTexts;                // all their lines, before fitting the view
};

DvrView::DvrView(QWidget* parent) : QWidget(parent), vtk_(std::make_unique<Vtk>()) {
  vtk_->renderer->SetBackground(0.06, 0.06, 0.08);
  vtk_->renderer->SetBackground2(0.18, 0.2, 0.26);
  vtk_->renderer->GradientBackgroundOn();
  vtk_->window->AddRenderer(vtk_->renderer);
  refineTimer_ = new QTimer(this);
  refineTimer_->setSingleShot(true);
  refineTimer_->setInterval(kRefineDelayMs);
  connect(refineTimer_, &QTimer::timeout, this, &DvrView::refine);
  vtkWidget_ = new QVTKOpenGLNativeWidget(this);
  vtkWidget_->setRenderWindow(vtk_->window);
  vtkWidget_->setFocusPolicy(Qt::StrongFocus);
  vtkWidget_->installEventFilter(this);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  vtk_->window->GetInteractor()->SetInteractorStyle(style);
  style->AddObserver(vtkCommand::StartInteractionEvent, this, &DvrView::onInteraction);
  style->AddObserver(vtkCommand::EndInteractionEvent, this, &DvrView::onInteraction);
  vtk_->cube = makeOrientationCube(vtk_->window->GetInteractor());
  vtk_->renderer->AddViewProp(vtk_->slice.prop());
  for (size_t c = 0; c < 2; ++c) {
    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    text->SetPosition(c == 0 ? 0.01 : 0.99, 0.99);
    vtkTextProperty* p = text->GetTextProperty();
    p->SetJustification(c == 0 ? VTK_TEXT_LEFT : VTK_TEXT_RIGHT);
    p->SetVerticalJustification(VTK_TEXT_TOP);
    p->SetColor(0.85, 0.85, 0.85);
    p->SetFontSize(13);
    p->ShadowOn();
    vtk_->renderer->AddViewProp(text);
    vtk_->corners[c] = text;
  }
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(vtkWidget_);
}

DvrView::~DvrView() = default;

const render::ViewSlice& DvrView::slice() const { return vtk_->slice; }

void DvrView::setAnnotations(const std::string& patientText, const std::string& studyText) {
  vtk_->cornerTexts = {patientText, studyText};
  fitAnnotations();
}

void DvrView::fitAnnotations() {
  // As the MPR panes do (render/mpr_scene): a view too narrow for both blocks side by side
  // keeps the first line of each.
  const double ratio = vtkWidget_->devicePixelRatioF();
  const int fontPx = static_cast<int>(std::lround(13 * ratio));
  const auto& [patient, study] = vtk_->cornerTexts;
  const bool compact =
      render::cornerTextsCollide(render::longestLine(patient), render::longestLine(study), fontPx, vtkWidget_->width() * ratio);
  vtk_->corners[0]->SetInput((compact ? render::firstLine(patient) : patient).c_str());
  vtk_->corners[1]->SetInput((compact ? render::firstLine(study) : study).c_str());
  for (auto& c : vtk_->corners) c->GetTextProperty()->SetFontSize(fontPx);
}

std::array<std::string, 2> DvrView::annotations() const { return vtk_->cornerTexts; }
vtkRenderer* DvrView::renderer() const { return vtk_->renderer; }

void DvrView::setSeries(std::shared_ptr<const OpenSeries> series) {
  refineTimer_->stop();
  if (editLod_) setEditLod(false);  // the new pipeline starts still
  if (vtk_->dvr) vtk_->renderer->RemoveViewProp(vtk_->dvr->volume);
  vtk_->dvr.reset();
  series_ = std::move(series);
  if (!series_) return;
  vtk_->dvr = render::makeDvr(series_->data, series_->scene, render::max3dTextureSize(vtk_->window));
  vtk_->renderer->AddViewProp(vtk_->dvr->volume);
  vtk_->slice.setVolume(series_->data);
  resetCamera();
}

void DvrView::clearSeries() { setSeries(nullptr); }

void DvrView::applyScene(const picking::Scene& scene, Redraw how) {
  if (vtk_->dvr && series_) {
    render::configureDvr(*vtk_->dvr, series_->data, scene);  // the still settings
    if (editLod_ || cameraDragging_) render::setInteractiveLod(*vtk_->dvr, true);  // a run of edits goes on
  }
  redraw(how);
}

void DvrView::resetCamera() {
  if (!series_) return;
  const core::Grid& g = series_->data.volume->grid;
  const std::array<double, 6> b = g.boundsLps();
  const core::Vec3 c = g.centreLps();
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  camera->SetFocalPoint(c.x, c.y, c.z);
  camera->SetPosition(c.x, c.y - 1000.0, c.z);  // anterior of the patient (-y in LPS)
  camera->SetViewUp(0, 0, 1);                    // superior up
  camera->SetViewAngle(30);
  vtk_->renderer->ResetCamera(b.data());
  // ResetCamera fits the bounding sphere; come a little closer so the anatomy fills the pane.
  camera->Dolly(1.25);
  vtk_->renderer->ResetCameraClippingRange(b.data());
  render();
}

void DvrView::setVolumeShown(bool shown) {
  if (vtk_->dvr) vtk_->dvr->volume->SetVisibility(shown ? 1 : 0);
  render();
}

bool DvrView::volumeShown() const { return vtk_->dvr && vtk_->dvr->volume->GetVisibility() != 0; }

void DvrView::showSlice(const core::Vec3& pointLps, const core::Vec3& normalLps) {
  if (!series_) return;
  vtk_->slice.setPlane(pointLps, normalLps);
  vtk_->slice.setShown(true);
  render();
}

void DvrView::showSlice(const render::SlicePlane& plane) {
  if (!series_) return;
  vtk_->slice.setPlane(plane);
  vtk_->slice.setShown(true);
  render();
}

void DvrView::moveSliceTo(const core::Vec3& pointLps) {
  if (!vtk_->slice.shown()) return;
  vtk_->slice.moveTo(pointLps);
  render();
}

void DvrView::hideSlice() {
  vtk_->slice.setShown(false);
  render();
}

void DvrView::setSliceWindowLevel(double window, double level, Redraw how) {
  vtk_->slice.setWindowLevel(window, level);
  if (vtk_->slice.shown()) redraw(how);
}

void DvrView::setSliceSlab(const render::Slab& slab) {
  // The pane re-sends its slab whenever its frame changes: a DVR frame only when it differs.
  const render::Slab& now = vtk_->slice.slab();
  if (now.thicknessMm == slab.thicknessMm && now.mode == slab.mode) return;
  vtk_->slice.setSlab(slab);
  if (vtk_->slice.shown()) render();
}

core::Vec3 DvrView::viewDirection() const {
  double d[3];
  vtk_->renderer->GetActiveCamera()->GetDirectionOfProjection(d);
  return core::normalized({d[0], d[1], d[2]});
}

bool DvrView::rayAt(const QPointF& logicalPos, picking::Ray& ray) const {
  return render::rayForClick(vtk_->renderer, vtkWidget_->devicePixelRatioF(), logicalPos.x(), logicalPos.y(), ray);
}

void DvrView::render() {
  renderDue_ = rendersHeld_;
  if (rendersHeld_) return;
  fitAnnotations();
  if (series_) {
    const std::array<double, 6> b = series_->data.volume->grid.boundsLps();
    vtk_->renderer->ResetCameraClippingRange(b.data());
  }
  vtk_->window->Render();
}

void DvrView::holdRenders(bool hold) {
  rendersHeld_ = hold;
  if (!hold && renderDue_) render();
}

void DvrView::onInteraction(vtkObject*, unsigned long event, void*) {
  cameraDragging_ = event == vtkCommand::StartInteractionEvent;
  if (!vtk_->dvr) return;
  // VTK's own level of detail while the camera is dragged (render::setInteractiveLod: the CPU
  // ray caster meets the interactor's desired update rate, which the interactor style sets on
  // the render window for the drag, the GPU one casts one ray per 2x2 pixels). A pick only
  // follows a click without drag and reads the scene, never the level of detail.
  render::setInteractiveLod(*vtk_->dvr, cameraDragging_);
  if (!cameraDragging_) {
    // The drag's end is the still frame, whatever edit was refining too.
    refineTimer_->stop();
    editLod_ = false;
    render();
  }
}

void DvrView::redraw(Redraw how) {
  if (how == Redraw::Interactive) renderInteractive();
  else if (editLod_ && !cameraDragging_) refine();  // the still frame now, not after the timer
  else render();
}

void DvrView::setEditLod(bool on) {
  editLod_ = on;
  render::setInteractiveLod(*vtk_->dvr, on);
  // What the interactor style does for a camera drag: the render window's desired update rate
  // is the time the CPU ray caster's AutoAdjustSampleDistances aims at (15 frames/s by default).
  vtkRenderWindowInteractor* interactor = vtk_->window->GetInteractor();
  vtk_->window->SetDesiredUpdateRate(on ? interactor->GetDesiredUpdateRate() : interactor->GetStillUpdateRate());
}

void DvrView::renderInteractive() {
  if (vtk_->dvr && !editLod_ && !cameraDragging_) setEditLod(true);
  render();
  if (editLod_) refineTimer_->start();  // restarted by every edit: refines after the last
}

void DvrView::refine() {
  refineTimer_->stop();
  if (!editLod_ || !vtk_->dvr) return;
  if (cameraDragging_) {  // the camera drag keeps its level of detail; its end draws the still frame
    editLod_ = false;
    return;
  }
  setEditLod(false);
  render();
}

double DvrView::lastRenderSeconds() const { return vtk_->renderer->GetLastRenderTimeInSeconds(); }

double DvrView::mmPerLogicalPixel() const {
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  const double heightPx = std::max(1, vtkWidget_->height());
  if (camera->GetParallelProjection()) return 2.0 * camera->GetParallelScale() / heightPx;
  const double halfAngle = camera->GetViewAngle() * M_PI / 360.0;
  return 2.0 * camera->GetDistance() * std::tan(halfAngle) / heightPx;
}

void DvrView::stepSlice(double slices) {
  if (!series_ || !vtk_->slice.shown()) return;
  vtk_->slice.moveAlongNormal(slices * series_->minSpacingMm);
  render();
  emit sliceMoved(vtk_->slice.pointLps());
}

bool DvrView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != vtkWidget_) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::Enter:  // keys act on the view under the pointer
      if (window() && window()->isActiveWindow()) vtkWidget_->setFocus(Qt::MouseFocusReason);
      return false;
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
      return handleMouse(event);
    case QEvent::Wheel: {
      if (!vtk_->slice.shown()) return false;  // the camera zooms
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
      draggingSlice_ = (mouse->modifiers() & Qt::ShiftModifier) && vtk_->slice.shown();
      return draggingSlice_;  // VTK must not start panning while the slice is dragged
    case QEvent::MouseMove: {
      if (!pressed_) return false;
      if ((mouse->pos() - pressPos_).manhattanLength() > kClickSlopPx) dragged_ = true;
      if (!draggingSlice_) return false;
      // Dragging up pushes the slice away from the viewer, at the focal plane's scale.
      const double dyPx = lastPos_.y() - mouse->pos().y();
      lastPos_ = mouse->pos();
      if (dyPx != 0 && series_) {
        vtk_->slice.moveAlongNormal(dyPx * mmPerLogicalPixel());
        render();
        emit sliceMoved(vtk_->slice.pointLps());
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
