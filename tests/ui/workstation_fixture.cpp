#include "tests/ui/workstation_fixture.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QVTKOpenGLNativeWidget.h>
#include <QTest>
#include <cmath>
#include <cstdlib>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "phantom/dicom_writer.h"
#include "phantom/model.h"
#include "ui/segment/segment_tool.h"

namespace wstest {

namespace {

using core::Vec3;


}  // namespace

core::Grid sphereGrid() {
  core::Grid grid;
  grid.dims = {64, 56, 48};
  grid.spacingMm = {1.5, 1.5, 2.0};
  const Vec3 half{0.5 * 1.5 * 63, 0.5 * 1.5 * 55, 0.5 * 2.0 * 47};
  grid.originLps = kSphere.centreLps - half;
  return grid;
}

phantom::Voxels sphereVoxels() {
  phantom::Phantom p;
  p.backgroundValue = -1000;
  p.add(phantom::Sphere{kSphere.centreLps, kSphere.radiusMm}, 500, "sphere");
  phantom::VoxelizeOptions options;
  options.supersample = 2;
  return phantom::voxelize(p, sphereGrid(), options);
}

// Written on first use, once per test binary, into a folder removed at exit.
QString sphereSeriesFolder() {
  static QTemporaryDir dir;
  static const QString folder = [] {
    try {
      phantom::SeriesOptions options;
      options.seriesDescription = "Sphere phantom";
      phantom::writeSeries(sphereVoxels(), options, (dir.path() + "/sphere").toStdString());
      return dir.path() + "/sphere";
    } catch (const std::exception& e) {
      ADD_FAILURE() << "cannot write the sphere series: " << e.what();
      return QString();
    }
  }();
  return folder;
}

picking::TransferFunction faintTf() {
  picking::TransferFunction tf;
  tf.name = "test-faint";
  tf.scalarOpacity.points = {{-1000, 0.0}, {0, 0.0}, {500, 0.01}, {3000, 0.01}};
  tf.color = {{-1000, 1, 1, 1}, {3000, 1, 1, 1}};
  tf.opacityUnitDistanceMm = 1.0;
  return tf;
}

picking::Ray cameraRay(ui::DvrView& view, const QPointF& logical) {
  vtkCamera* camera = view.renderer()->GetActiveCamera();
  double pos[3], focal[3], up[3];
  camera->GetPosition(pos);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  const double dpr = view.vtkWidget()->devicePixelRatioF();
  const double widthPx = std::round(view.vtkWidget()->width() * dpr);
  const double heightPx = std::round(view.vtkWidget()->height() * dpr);
  const double px = std::floor(logical.x() * dpr) + 0.5, py = std::floor(logical.y() * dpr) + 0.5;
  const Vec3 forward = core::normalized(Vec3{focal[0], focal[1], focal[2]} - Vec3{pos[0], pos[1], pos[2]});
  const Vec3 right = core::normalized(core::cross(forward, {up[0], up[1], up[2]}));
  const Vec3 trueUp = core::cross(right, forward);
  const double t = std::tan(camera->GetViewAngle() * M_PI / 360.0);
  const double ndcX = 2.0 * px / widthPx - 1.0, ndcY = 1.0 - 2.0 * py / heightPx;
  const Vec3 dir = forward + (ndcX * t * widthPx / heightPx) * right + (ndcY * t) * trueUp;
  return {{pos[0], pos[1], pos[2]}, core::normalized(dir)};
}

core::Vec3 nearestToCentre(const picking::Ray& ray) {
  const Vec3 d = core::normalized(ray.direction);
  return ray.originLps + dot(kSphere.centreLps - ray.originLps, d) * d;
}

core::Vec3 sphereEntry(const picking::Ray& ray) {
  const Vec3 d = core::normalized(ray.direction);
  const Vec3 nearest = nearestToCentre(ray);
  const double offAxis = core::norm(nearest - kSphere.centreLps);
  const double halfChord = std::sqrt(std::max(0.0, kSphere.radiusMm * kSphere.radiusMm - offAxis * offAxis));
  return nearest - halfChord * d;
}

double mmPerDevicePixel(ui::DvrView& view) {
  vtkCamera* camera = view.renderer()->GetActiveCamera();
  const double heightPx = view.vtkWidget()->height() * view.vtkWidget()->devicePixelRatioF();
  return 2.0 * camera->GetDistance() * std::tan(camera->GetViewAngle() * M_PI / 360.0) / heightPx;
}

bool waitFor(const std::function<bool()>& condition, int timeoutMs) {
  QElapsedTimer timer;
  timer.start();
  while (!condition()) {
    if (timer.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QTest::qWait(10);
  }
  return true;
}

bool waitForSegmentEdit(ui::MainWindow& window, int timeoutMs) {
  return waitFor([&window] { return !window.segmentTool()->busy(); }, timeoutMs);
}

bool waitForSegmentsDerived(ui::MainWindow& window, int timeoutMs) {
  return waitFor([&window] { return !window.segmentTool()->deriving(); }, timeoutMs);
}

void WorkstationTest::SetUp() {
  SIGHTLINE_REQUIRE_DISPLAY();
  window = std::make_unique<ui::MainWindow>();
  window->resize(1100, 760);  // small frames keep llvmpipe fast
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
}

void WorkstationTest::TearDown() { window.reset(); }

void WorkstationTest::openSphereSeries() {
  ASSERT_FALSE(sphereSeriesFolder().isEmpty());
  bool opened = false;
  QString failure;
  QObject scope;  // disconnects the lambdas (which capture locals) when this returns
  QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
  QObject::connect(window.get(), &ui::MainWindow::loadFailed, &scope,
                   [&failure](const QString& message) { failure = message.isEmpty() ? "?" : message; });
  window->openFolder(sphereSeriesFolder());
  ASSERT_TRUE(waitFor([&] { return opened || !failure.isEmpty(); }, 60000)) << "loading timed out";
  ASSERT_TRUE(failure.isEmpty()) << failure.toStdString();
  window->setTransferFunction(faintTf());
  QApplication::processEvents();
  window->renderAll();
}

QPoint WorkstationTest::dvrCentre() const {
  const QWidget* w = window->dvrView()->vtkWidget();
  return {w->width() / 2, w->height() / 2};
}

void WorkstationTest::click(const QPoint& logical) {
  QTest::mouseClick(window->dvrView()->vtkWidget(), Qt::LeftButton, Qt::NoModifier, logical);
  QApplication::processEvents();
}

void WorkstationTest::saveArtifact(const QString& name) {
  const QString dir = QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts";
  QDir().mkpath(dir);
  QString error;
  EXPECT_TRUE(window->saveScreenshot(dir + "/" + name + ".png", &error)) << error.toStdString();
}

}  // namespace wstest
