#include "tests/ui/mpr_test_support.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <vtkCamera.h>

#include "ui/views/mpr_view.h"

namespace mprtest {
namespace {

using core::Mat3;
using core::Vec3;

}  // namespace

core::Grid geometry(std::array<int64_t, 3> dims, Vec3 spacingMm, const Mat3& direction,
                      const Vec3& centreLps) {
  core::Grid g;
  g.dims = dims;
  g.spacingMm = spacingMm;
  g.direction = direction;
  const Vec3 halfMm{0.5 * spacingMm[0] * (dims[0] - 1), 0.5 * spacingMm[1] * (dims[1] - 1),
                    0.5 * spacingMm[2] * (dims[2] - 1)};
  const Vec3 origin = centreLps - mul(direction, halfMm);
  g.originLps = {origin.x, origin.y, origin.z};
  return g;
}

std::shared_ptr<const io::Volume> fieldVolume(const core::Grid& g, const LinearField& field,
                                               const std::string& modality) {
  auto volume = std::make_shared<io::Volume>();
  volume->grid = g;
  volume->type = core::VoxelType::Float32;
  volume->modality = modality;
  volume->floatVoxels.resize(static_cast<size_t>(volume->voxelCount()));
  size_t n = 0;
  for (int64_t k = 0; k < g.dims[2]; ++k)
    for (int64_t j = 0; j < g.dims[1]; ++j)
      for (int64_t i = 0; i < g.dims[0]; ++i) {
        const Vec3 mm{g.spacingMm[0] * i, g.spacingMm[1] * j, g.spacingMm[2] * k};
        const Vec3 lps = Vec3{g.originLps[0], g.originLps[1], g.originLps[2]} + mul(g.direction, mm);
        volume->floatVoxels[n++] = static_cast<float>(field.at(lps));
      }
  return volume;
}

Mat3 rotation(const Vec3& axis, double degrees) {
  const Vec3 a = normalized(axis);
  const double t = degrees * 3.14159265358979323846 / 180.0, c = std::cos(t), s = std::sin(t), C = 1 - c;
  return {c + a.x * a.x * C,       a.x * a.y * C - a.z * s, a.x * a.z * C + a.y * s,
          a.y * a.x * C + a.z * s, c + a.y * a.y * C,       a.y * a.z * C - a.x * s,
          a.z * a.x * C - a.y * s, a.z * a.y * C + a.x * s, c + a.z * a.z * C};
}

Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) m[3 * r + c] += a[3 * r + k] * b[3 * k + c];
  return m;
}

render::VtkVolume showVolume(ui::MprView& view, std::shared_ptr<const io::Volume> volume) {
  render::VtkVolume wrapped = render::wrapVolume(std::move(volume));
  view.setVolume(wrapped.image, wrapped.modelToLps, wrapped.volume);
  return wrapped;
}

Vec3 pixelToLps(vtkCamera* camera, int widthPx, int heightPx, const QPoint& p, const Vec3& pointOnPlaneLps) {
  double f[3], up[3], dop[3];
  camera->GetFocalPoint(f);
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(dop);
  const Vec3 focal{f[0], f[1], f[2]}, upLps = core::normalized({up[0], up[1], up[2]}), view{dop[0], dop[1], dop[2]};
  const Vec3 right = cross(view, upLps);
  const double mmPerPx = 2 * camera->GetParallelScale() / heightPx;
  const Vec3 onNear = focal + ((p.x() + 0.5) - 0.5 * widthPx) * mmPerPx * right +
                      (0.5 * heightPx - (p.y() + 0.5)) * mmPerPx * upLps;
  return onNear + dot(pointOnPlaneLps - onNear, view) * view;
}

QPointF lpsToPixel(vtkCamera* camera, int widthPx, int heightPx, const Vec3& lps) {
  double f[3], up[3], dop[3];
  camera->GetFocalPoint(f);
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(dop);
  const Vec3 focal{f[0], f[1], f[2]}, upLps = core::normalized({up[0], up[1], up[2]}), view{dop[0], dop[1], dop[2]};
  const Vec3 right = cross(view, upLps);
  const double mmPerPx = 2 * camera->GetParallelScale() / heightPx;
  return {0.5 * widthPx + dot(lps - focal, right) / mmPerPx - 0.5,
          0.5 * heightPx - dot(lps - focal, upLps) / mmPerPx - 0.5};
}

double expectedGrey(double value, double window, double level) {
  const double t = (value - (level - 0.5 * window)) / window;
  return 255.0 * std::clamp(t, 0.0, 1.0);
}

std::unique_ptr<ui::MprView> shownPane(render::PatientPlane plane, int widthPx, int heightPx, bool* exposed) {
  auto view = std::make_unique<ui::MprView>(plane);
  view->resize(widthPx, heightPx);
  view->show();
  *exposed = QTest::qWaitForWindowExposed(view.get());
  return view;
}

QImage grabPane(ui::MprView& view) {
  QApplication::processEvents();
  return view.vtkWidget()->grabFramebuffer();
}

std::string saveScreenshot(const QImage& image, const std::string& name) {
  const std::string path = std::string(SIGHTLINE_BINARY_DIR) + "/tests/ui/" + name + ".png";
  image.save(QString::fromStdString(path));
  return path;
}

void sendMouse(ui::MprView& view, QEvent::Type type, const QPoint& p, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers) {
  QWidget* target = view.vtkWidget();
  QMouseEvent event(type, QPointF(p), QPointF(target->mapToGlobal(p)), button, buttons, modifiers);
  QApplication::sendEvent(target, &event);
}

void sendLeftDrag(ui::MprView& view, const QPoint& from, const QPoint& to) {
  sendMouse(view, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  sendMouse(view, QEvent::MouseMove, (from + to) / 2, Qt::NoButton, Qt::LeftButton);
  QApplication::processEvents();
  sendMouse(view, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
  sendMouse(view, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  QApplication::processEvents();
}

void sendWheel(ui::MprView& view, const QPoint& p, int angleDeltaY, Qt::KeyboardModifiers modifiers) {
  QWidget* target = view.vtkWidget();
  QWheelEvent event(QPointF(p), QPointF(target->mapToGlobal(p)), QPoint(), QPoint(0, angleDeltaY),
                    Qt::NoButton, modifiers, Qt::NoScrollPhase, false);
  QApplication::sendEvent(target, &event);
}

void sendKey(ui::MprView& view, int key) {
  QKeyEvent press(QEvent::KeyPress, key, Qt::NoModifier);
  QApplication::sendEvent(view.vtkWidget(), &press);
  QKeyEvent release(QEvent::KeyRelease, key, Qt::NoModifier);
  QApplication::sendEvent(view.vtkWidget(), &release);
}

}  // namespace mprtest
