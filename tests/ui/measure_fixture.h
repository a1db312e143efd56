// The window the ruler and angle tests run in (measure_tool_test, measure_edit_test): a sphere
// written as a real DICOM series on an oblique, anisotropic grid, opened through the loader
// with a surface transfer function. Truths: the analytic sphere (entry(): where a ray first
// meets it) and the pixels the panes' own VTK cameras put points at.
#pragma once
#include <QApplication>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkActor2DCollection.h>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTextActor.h>

#include "phantom/dicom_writer.h"
#include "phantom/model.h"
#include "tests/ui/workstation_fixture.h"
#include "ui/measure/measure_tool.h"
#include "ui/views/mpr_view.h"

namespace measuretest {

using core::Vec3;
using ui::MeasureTool;

inline const Vec3 kCentre{-8, 14, 40};
inline constexpr double kRadius = 26;

inline core::Mat3 rotation(Vec3 axis, double deg) {
  const Vec3 u = core::normalized(axis);
  const double a = deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a), t = 1 - c;
  return {t * u.x * u.x + c,       t * u.x * u.y - s * u.z, t * u.x * u.z + s * u.y,
          t * u.x * u.y + s * u.z, t * u.y * u.y + c,       t * u.y * u.z - s * u.x,
          t * u.x * u.z - s * u.y, t * u.y * u.z + s * u.x, t * u.z * u.z + c};
}

// 0.9 x 1.1 x 1.6 mm voxels, the axes turned 20 degrees about an oblique axis, centred on the sphere.
inline core::Grid obliqueGrid() {
  core::Grid g;
  g.dims = {76, 64, 44};
  g.spacingMm = {0.9, 1.1, 1.6};
  g.direction = rotation({1, 1, 0.5}, 20);
  const Vec3 halfIndex{0.5 * 75 * 0.9, 0.5 * 63 * 1.1, 0.5 * 43 * 1.6};
  g.originLps = kCentre - mul(g.direction, halfIndex);
  return g;
}
inline constexpr double kHalfVoxel = 0.5 * 0.9;  // half the finest spacing

inline QString obliqueSeries() {
  static QTemporaryDir dir;
  static const QString folder = [] {
    phantom::Phantom p;
    p.backgroundValue = -1000;
    p.add(phantom::Sphere{kCentre, kRadius}, 500, "sphere");
    phantom::VoxelizeOptions options;
    options.supersample = 3;
    phantom::SeriesOptions series;
    series.seriesDescription = "Oblique sphere";
    phantom::writeSeries(phantom::voxelize(p, obliqueGrid(), options), series, (dir.path() + "/oblique").toStdString());
    return dir.path() + "/oblique";
  }();
  return folder;
}

// Opaque from just below the half-way value between air and sphere, sampled every 0.3 mm (a
// TF file's own sample distance): the front of a pick is the surface, to a fraction of a sample.
inline picking::TransferFunction surfaceTf() {
  picking::TransferFunction tf;
  tf.name = "test-surface";
  tf.sampleDistanceMm = 0.3;
  tf.scalarOpacity.points = {{-1000, 0.0}, {-270, 0.0}, {-230, 1.0}, {3000, 1.0}};
  tf.color = {{-1000, 1, 1, 1}, {3000, 1, 1, 1}};
  tf.opacityUnitDistanceMm = 1.0;
  return tf;
}

inline Vec3 entry(const picking::Ray& ray) {
  const Vec3 d = core::normalized(ray.direction);
  const Vec3 nearest = ray.originLps + dot(kCentre - ray.originLps, d) * d;
  const double off = norm(nearest - kCentre);
  return nearest - std::sqrt(std::max(0.0, kRadius * kRadius - off * off)) * d;
}

// Every text actor a pane's window draws (the labels, the pane's own texts), from its renderers.
inline std::vector<vtkTextActor*> textActors(QVTKOpenGLNativeWidget* widget) {
  std::vector<vtkTextActor*> texts;
  vtkRendererCollection* renderers = widget->renderWindow()->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* r = renderers->GetNextItem()) {
    vtkActor2DCollection* actors = r->GetActors2D();
    actors->InitTraversal();
    while (vtkActor2D* a = actors->GetNextActor2D())
      if (auto* text = vtkTextActor::SafeDownCast(a); text && text->GetInput()) texts.push_back(text);
  }
  return texts;
}

// The measurement labels ("L-1  42.3 mm") a pane's window shows.
inline QStringList measureLabels(QVTKOpenGLNativeWidget* widget) {
  QStringList labels;
  for (vtkTextActor* text : textActors(widget)) {
    const QString s = QString::fromUtf8(text->GetInput());
    if (text->GetVisibility() && s.contains(QRegularExpression("^[LA]-\\d+ "))) labels << s;
  }
  return labels;
}

class MeasureToolTest : public wstest::WorkstationTest {
 protected:
  void SetUp() override {
    WorkstationTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    bool opened = false;
    QObject scope;
    QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
    window->openFolder(obliqueSeries());
    ASSERT_TRUE(wstest::waitFor([&] { return opened; }, 60000)) << "loading timed out";
    window->setTransferFunction(surfaceTf());
    window->renderAll();
    QApplication::processEvents();
  }
  MeasureTool& tool() { return *window->measureTool(); }
  // For the tests that place points without the 3D view: its volume hidden renders fast.
  void hideVolume() {
    window->setDvrShown(false);
    QApplication::processEvents();
  }
  ui::DvrView& dvr() { return *window->dvrView(); }
  // A click in the 3D view; returns the analytic surface point under it.
  Vec3 clickDvrAt(const QPoint& p) {
    const Vec3 truth = entry(wstest::cameraRay(dvr(), p));
    QTest::mouseClick(dvr().vtkWidget(), Qt::LeftButton, Qt::NoModifier, p);
    QApplication::processEvents();
    return truth;
  }
  void turnCamera(double azimuthDeg, double elevationDeg) {
    vtkCamera* camera = dvr().renderer()->GetActiveCamera();
    camera->Azimuth(azimuthDeg);
    camera->Elevation(elevationDeg);
    camera->OrthogonalizeViewUp();
    dvr().renderer()->ResetCameraClippingRange();
    dvr().render();
    QApplication::processEvents();
  }
  // The logical widget pixel of an LPS point in an MPR pane, from its VTK camera.
  static QPoint mprPixel(ui::MprView& pane, const Vec3& lps) {
    vtkRenderer* r = pane.renderer();
    r->SetWorldPoint(lps.x, lps.y, lps.z, 1);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    const double dpr = pane.vtkWidget()->devicePixelRatioF();
    return {int(std::lround(d[0] / dpr)), int(std::lround(pane.vtkWidget()->height() - d[1] / dpr))};
  }
};

}  // namespace measuretest
