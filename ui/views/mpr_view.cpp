#include "ui/views/mpr_view.h"

#include <QEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "render/mpr_scene.h"

namespace ui {
namespace {

using core::Vec3;

double voxelValue(const io::Volume& volume, const std::array<int, 3>& ijk) {
  const auto& d = volume.grid.dims;
  const size_t index = static_cast<size_t>(ijk[0] + d[0] * (ijk[1] + d[1] * static_cast<int64_t>(ijk[2])));
  return volume.valueAt(int64_t(index));
}

}  // namespace

MprView::MprView(render::PatientPlane plane, QWidget* parent)
    : QWidget(parent),
      plane_(plane),
      scrollSign_(dot(render::sliceScrollDirection(plane), -1.0 * render::planeAxes(plane).towardsViewerLps)),
      scene_(std::make_unique<render::MprScene>(plane)) {
  buildWidget();
}

MprView::MprView(const std::string& name, QWidget* parent)
    : QWidget(parent),
      plane_(render::PatientPlane::Axial),
      scene_(std::make_unique<render::MprScene>(name, render::kPickedPlaneColour,
                                                render::planeAxes(render::PatientPlane::Axial))) {
  buildWidget();
}

void MprView::buildWidget() {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  vtkWidget_ = new QVTKOpenGLNativeWidget(this);
  auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window->SetMultiSamples(0);  // 2D images and lines: multisampling only costs (a lot under llvmpipe)
  vtkWidget_->setRenderWindow(window);
  scene_->attach(window);
  // No interactor style: its key bindings (wireframe, stereo, ...) must not fire in a pane.
  if (vtkRenderWindowInteractor* interactor = window->GetInteractor()) interactor->SetInteractorStyle(nullptr);
  // All interaction is handled here (eventFilter); VTK's interactor style never sees events.
  vtkWidget_->installEventFilter(this);
  vtkWidget_->setMouseTracking(true);
  vtkWidget_->setFocusPolicy(Qt::StrongFocus);
  setFocusProxy(vtkWidget_);
  layout->addWidget(vtkWidget_);
  setMinimumSize(120, 120);
}

MprView::~MprView() = default;

void MprView::setVolume(vtkImageData* image, vtkMatrix4x4* modelToLps,
                        std::shared_ptr<const io::Volume> volume) {
  if (!image || !modelToLps || !volume || volume->voxelCount() <= 0) {
    clearVolume();
    return;
  }
  volume_ = std::move(volume);
  grid_ = volume_->grid;
  double range[2];
  image->GetScalarRange(range);
  const picking::Rescale rescale{volume_->rescale.slope, volume_->rescale.intercept};
  scalarSpan_ = std::max(1.0, (range[1] - range[0]) * rescale.slope);  // in values, as window/level
  scene_->setVolume(image, modelToLps, grid_, range[0], rescale);
  defaultWindowLevel_ = render::defaultWindowLevel(*volume_);
  windowLevel_ = defaultWindowLevel_;
  scene_->setWindowLevel(windowLevel_);
  // The centre of the volume, from the same matrix VTK uses.
  const auto corners = grid_.cornersLps();
  crosshairLps_ = 0.5 * (corners[0] + corners[7]);
  scene_->setCrosshair(crosshairLps_);
  updateTexts();
  render();
  emit planeChanged();
}

void MprView::clearVolume() {
  scene_->clearVolume();
  volume_.reset();
  render();
  emit planeChanged();
}

bool MprView::hasVolume() const { return volume_ != nullptr; }

void MprView::setCrosshair(const Vec3& lps) {
  crosshairLps_ = lps;
  if (!hasVolume()) return;
  scene_->setCrosshair(lps);
  updateTexts();
  render();
  emit planeChanged();
}

Vec3 MprView::crosshair() const { return crosshairLps_; }

void MprView::setWindowLevel(double window, double level) {
  windowLevel_ = {std::max(1.0, window), level};
  scene_->setWindowLevel(windowLevel_);
  updateTexts();
  render();
}

render::WindowLevel MprView::windowLevel() const { return windowLevel_; }

void MprView::setFrame(const render::PlaneAxes& axes) {
  scene_->setAxes(axes);
  setSlab(requestedSlab_);  // the extent along the new normal may clamp differently
  if (!hasVolume()) return;
  updateTexts();
  render();
  emit planeChanged();
}

render::PlaneAxes MprView::frame() const { return scene_->axes(); }

Vec3 MprView::scrollDirection() const { return -scrollSign_ * scene_->axes().towardsViewerLps; }

void MprView::setCrossLines(const std::array<render::CrossLine, 2>& lines) {
  scene_->setCrossLines(lines);
  render();
}

std::array<render::CrossLine, 2> MprView::crossLines() const { return scene_->crossLines(); }

void MprView::setRotationHandlesShown(bool shown) {
  scene_->setRotationHandlesShown(shown);
  render();
}

void MprView::setDraft(bool draft) {
  scene_->setDraft(draft);
  render();
}

void MprView::setSlab(const render::Slab& slab) {
  requestedSlab_ = slab;
  render::Slab s = slab;
  if (!std::isfinite(s.thicknessMm) || s.thicknessMm < 0) s.thicknessMm = 0;
  const double extent = scene_->depthExtentMm();
  slabClamped_ = hasVolume() && s.thicknessMm > extent;
  if (slabClamped_) s.thicknessMm = extent;
  scene_->setSlab(s);
  if (!hasVolume()) return;
  updateTexts();
  render();
  emit slabChanged();
}

render::Slab MprView::slab() const { return scene_->slab(); }

void MprView::changeSlabByUser(const render::Slab& slab) {
  if (!hasVolume()) return;
  setSlab(slab);
}

void MprView::resetView() {
  scene_->resetView();
  render();
}

render::PatientPlane MprView::plane() const { return plane_; }
QVTKOpenGLNativeWidget* MprView::vtkWidget() const { return vtkWidget_; }

double MprView::sliceStepMm() const {
  return hasVolume() ? render::sliceStepMm(grid_, scrollDirection()) : 1.0;
}

vtkImageData* MprView::sliceImage() const { return scene_->sliceImage(); }
vtkMatrix4x4* MprView::sliceToLps() const { return scene_->sliceToLps(); }
vtkRenderer* MprView::renderer() const { return scene_->renderer(); }
std::array<std::string, 4> MprView::orientationLabels() const { return scene_->orientationLabels(); }

void MprView::setAnnotations(const std::string& patientText, const std::string& studyText) {
  annotations_ = {patientText, studyText};
  scene_->setAnnotations(patientText, studyText);
  render();
}

std::string MprView::sliceText() const {
  if (!hasVolume()) return "";
  const Vec3 normal = scrollDirection();
  const int axis = render::sliceAxis(grid_, normal);
  const double index = grid_.lpsToIndex(crosshairLps_)[axis];
  const int count = grid_.dims[static_cast<size_t>(axis)];
  const int slice = static_cast<int>(std::lround(index)) + 1;  // 1-based, as scanners number images
  // The position along the scroll axis, named by the side it lies on: "S 45.0 mm", "I 12.5 mm".
  const double positionMm = dot(crosshairLps_, normal);
  const std::string side = render::orientationLetters(positionMm >= 0 ? normal : -1.0 * normal);
  // How thick one slice of the pane is: the volume's spacing along its normal.
  const double thickMm = sliceStepMm();
  char text[200];
  if (slice >= 1 && slice <= count)
    std::snprintf(text, sizeof text, "Slice %d/%d, %.1f mm thick\n%s %.1f mm", slice, count, thickMm, side.c_str(),
                  std::abs(positionMm));
  else
    std::snprintf(text, sizeof text, "Outside (%d slices)\n%s %.1f mm", count, side.c_str(), std::abs(positionMm));
  const render::Slab s = scene_->slab();
  if (s.thicknessMm <= 0) return text;
  static const char* kModes[] = {"MIP", "MinIP", "Mean"};
  char slabText[96];
  std::snprintf(slabText, sizeof slabText, "\n%s slab %.1f mm%s", kModes[static_cast<int>(s.mode)], s.thicknessMm,
                slabClamped_ ? " (clamped to the volume)" : "");
  return std::string(text) + slabText;
}

Vec3 MprView::widgetToLps(const QPoint& widgetPos) const {
  const double ratio = vtkWidget_->devicePixelRatioF();
  // Pixel centres: Qt counts rows from the top, VTK's display from the bottom.
  const double x = (widgetPos.x() + 0.5) * ratio;
  const double y = (vtkWidget_->height() - (widgetPos.y() + 0.5)) * ratio;
  return scene_->displayToLps(x, y);
}

QPointF MprView::lpsToWidget(const Vec3& lps) const {
  vtkRenderer* r = scene_->renderer();
  r->SetWorldPoint(lps.x, lps.y, lps.z, 1);
  r->WorldToDisplay();
  const double* d = r->GetDisplayPoint();
  const double ratio = vtkWidget_->devicePixelRatioF();
  return {d[0] / ratio - 0.5, vtkWidget_->height() - d[1] / ratio - 0.5};  // inverse of widgetToLps
}

void MprView::updateTexts() {
  char wl[64];
  std::snprintf(wl, sizeof wl, "W %.0f  L %.0f", windowLevel_.window, windowLevel_.level);
  scene_->setTexts(sliceText(), wl);
}

void MprView::render() {
  // One VTK render per event-loop turn however many changes arrive (wheel bursts, the three
  // linked panes following a drag); QVTKOpenGLNativeWidget then shows it on its next paint.
  // The camera follows at once, so a click before that render maps through the new view.
  scene_->setDevicePixelRatio(vtkWidget_->devicePixelRatioF());
  scene_->updateForViewport();
  if (renderPending_) return;
  renderPending_ = true;
  QTimer::singleShot(0, this, [this] {
    renderPending_ = false;
    vtkWidget_->renderWindow()->Render();
  });
}

void MprView::stepSlices(int slices) {
  if (!hasVolume() || slices == 0) return;
  const Vec3 normal = scrollDirection();
  // Keep the slice within the volume's extent along the normal.
  double lowMm = 1e300, highMm = -1e300;
  for (const Vec3& c : grid_.cornersLps()) {
    lowMm = std::min(lowMm, dot(c, normal));
    highMm = std::max(highMm, dot(c, normal));
  }
  const double step = sliceStepMm();
  const double current = dot(crosshairLps_, normal);
  double target = current + slices * step;
  if (target > highMm + 1e-6 * step) target = current + std::floor((highMm - current) / step + 1e-6) * step;
  if (target < lowMm - 1e-6 * step) target = current - std::floor((current - lowMm) / step + 1e-6) * step;
  if (target == current) return;
  setCrosshair(crosshairLps_ + (target - current) * normal);
  emit sliceChanged(crosshairLps_);
}

bool MprView::eventFilter(QObject* watched, QEvent* event) {
  if (watched != vtkWidget_) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::Enter:
      // The keys (W/L presets, slab, slices) act on the pane under the pointer, as the wheel does.
      if (window() && window()->isActiveWindow()) vtkWidget_->setFocus(Qt::MouseFocusReason);
      return false;
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::Leave:
      return handleMouse(event);
    case QEvent::KeyPress:
      return handleKey(event);
    default:
      return QWidget::eventFilter(watched, event);
  }
}

bool MprView::handleMouse(QEvent* event) {
  if (event->type() == QEvent::Leave) {
    emit cursorLeft();
    return true;
  }
  if (event->type() == QEvent::Wheel) {
    auto* wheel = static_cast<QWheelEvent*>(event);
    wheelAccumulator_ += wheel->angleDelta().y();
    const int steps = wheelAccumulator_ / 120;  // one notch = 120; touchpads send fractions
    wheelAccumulator_ -= steps * 120;
    if (wheel->modifiers() & Qt::ControlModifier) {  // Ctrl+wheel zooms, as in Slicer
      if (!hasVolume() || steps == 0) return true;
      scene_->zoomBy(std::pow(1.1, steps));
      render();
    } else {
      stepSlices(steps);
    }
    return true;
  }
  auto* mouse = static_cast<QMouseEvent*>(event);
  const QPoint pos = mouse->pos();
  switch (event->type()) {
    case QEvent::MouseButtonDblClick:
      emit maximiseToggled();
      return true;
    case QEvent::MouseButtonPress:
      vtkWidget_->setFocus(Qt::MouseFocusReason);
      if (dragButton_ == Qt::NoButton) {
        dragButton_ = mouse->button();
        pressPos_ = lastPos_ = pos;
        dragged_ = false;
        pressWindowLevel_ = windowLevel_;
      }
      return true;
    case QEvent::MouseButtonRelease:
      if (mouse->button() == dragButton_) {
        if (dragButton_ == Qt::LeftButton && (!dragged_ || (mouse->modifiers() & Qt::ShiftModifier)))
          moveCrosshairTo(pos);
        dragButton_ = Qt::NoButton;
      }
      return true;
    case QEvent::MouseMove:
      reportCursor(pos);
      if (dragButton_ == Qt::NoButton) {
        if (mouse->modifiers() & Qt::ShiftModifier) moveCrosshairTo(pos);
        return true;
      }
      if ((pos - pressPos_).manhattanLength() > kClickSlopPx) dragged_ = true;
      if (dragged_) drag(pos, mouse->modifiers());
      lastPos_ = pos;
      return true;
    default:
      return false;
  }
}

void MprView::drag(const QPoint& pos, Qt::KeyboardModifiers modifiers) {
  if (!hasVolume()) return;
  const QPoint delta = pos - lastPos_;
  const double ratio = vtkWidget_->devicePixelRatioF();
  switch (dragButton_) {
    case Qt::LeftButton:
      if (modifiers & Qt::ShiftModifier) {
        moveCrosshairTo(pos);
      } else {
        // The whole data range per pane width/height; measured from the press, so it is reversible.
        const QPoint total = pos - pressPos_;
        const double window = pressWindowLevel_.window + scalarSpan_ * total.x() / std::max(1, vtkWidget_->width());
        const double level = pressWindowLevel_.level - scalarSpan_ * total.y() / std::max(1, vtkWidget_->height());
        setWindowLevel(window, level);
        emit windowLevelChanged(windowLevel_.window, windowLevel_.level);
      }
      break;
    case Qt::RightButton:
      scene_->zoomBy(std::exp(-0.01 * delta.y()));  // drag up zooms in
      render();
      break;
    case Qt::MiddleButton:
      scene_->panByPixels(delta.x() * ratio, delta.y() * ratio);
      render();
      break;
    default:
      break;
  }
}

void MprView::moveCrosshairTo(const QPoint& pos) {
  if (!hasVolume()) return;
  setCrosshair(widgetToLps(pos));
  emit crosshairMoved(crosshairLps_);
}

void MprView::reportCursor(const QPoint& pos) {
  if (!hasVolume()) return;
  const Vec3 lps = widgetToLps(pos);
  const Vec3 index = grid_.lpsToIndex(lps);
  std::array<int, 3> ijk{};
  bool inside = true;
  for (int a = 0; a < 3; ++a) {
    ijk[static_cast<size_t>(a)] = static_cast<int>(std::lround(index[a]));
    inside = inside && ijk[static_cast<size_t>(a)] >= 0 && ijk[static_cast<size_t>(a)] < grid_.dims[static_cast<size_t>(a)];
  }
  emit cursorMoved(lps, inside, ijk, inside ? voxelValue(*volume_, ijk) : 0.0);
}

bool MprView::handleKey(QEvent* event) {
  auto* key = static_cast<QKeyEvent*>(event);
  const auto& presets = render::ctWindowLevelPresets();
  switch (key->key()) {
    case Qt::Key_PageUp:
    case Qt::Key_Up:
      stepSlices(1);
      return true;
    case Qt::Key_PageDown:
    case Qt::Key_Down:
      stepSlices(-1);
      return true;
    case Qt::Key_1:
    case Qt::Key_2:
    case Qt::Key_3:
    case Qt::Key_4: {
      if (!hasVolume()) return true;
      const render::WindowLevel wl = presets[static_cast<size_t>(key->key() - Qt::Key_1)].windowLevel;
      setWindowLevel(wl.window, wl.level);
      emit windowLevelChanged(windowLevel_.window, windowLevel_.level);
      return true;
    }
    case Qt::Key_0:
      if (!hasVolume()) return true;
      setWindowLevel(defaultWindowLevel_.window, defaultWindowLevel_.level);
      emit windowLevelChanged(windowLevel_.window, windowLevel_.level);
      return true;
    case Qt::Key_R:
      resetView();
      return true;
    case Qt::Key_S: {  // slab mode: MIP -> MinIP -> mean -> MIP (M is the ruler tool)
      render::Slab s = slab();
      s.mode = static_cast<render::SlabMode>((static_cast<int>(s.mode) + 1) % 3);
      changeSlabByUser(s);
      return true;
    }
    case Qt::Key_BracketRight:
    case Qt::Key_BracketLeft: {  // 2 mm thicker / thinner (0 = thin)
      render::Slab s = slab();
      s.thicknessMm = std::max(0.0, s.thicknessMm + (key->key() == Qt::Key_BracketRight ? 2.0 : -2.0));
      changeSlabByUser(s);
      return true;
    }
    default:
      return false;  // e.g. shortcuts of the main window
  }
}

}  // namespace ui
