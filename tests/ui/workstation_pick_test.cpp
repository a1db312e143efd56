// Click-to-slice on the real window: a click on the 3D view picks what the analytic sphere
// says is there, moves every MPR crosshair to it and shows a slice facing the viewer; the
// slice moves along its normal; a second click hides the DVR. Also run with QT_SCALE_FACTOR=2
// (workstation_hidpi_test), where every expectation must hold unchanged.
#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QStatusBar>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>
#include <cstdlib>

#include "render/view_slice.h"
#include "tests/ui/workstation_fixture.h"
#include "ui/measure/profile_plot.h"
#include "ui/views/mpr_view.h"

namespace wstest {
namespace {

using core::Vec3;

double alongRay(const Vec3& error, const picking::Ray& ray) { return std::abs(dot(error, core::normalized(ray.direction))); }
double acrossRay(const Vec3& error, const picking::Ray& ray) {
  const Vec3 d = core::normalized(ray.direction);
  return core::norm(error - dot(error, d) * d);
}

void expectNear(const Vec3& a, const Vec3& b, double tolMm, const char* what) {
  EXPECT_LT(core::norm(a - b), tolMm) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                         << b.x << ", " << b.y << ", " << b.z << ")";
}

void expectCrosshairsAt(ui::MainWindow& window, const Vec3& p) {
  for (auto plane : {render::PatientPlane::Axial, render::PatientPlane::Coronal, render::PatientPlane::Sagittal})
    expectNear(window.mprView(plane)->crosshair(), p, 1e-6, render::planeName(plane));
}

using PickTest = WorkstationTest;

TEST_F(PickTest, RunsAtTheRequestedDevicePixelRatio) {
  const char* scale = std::getenv("QT_SCALE_FACTOR");
  const double expected = scale ? std::atof(scale) : 1.0;
  EXPECT_DOUBLE_EQ(window->dvrView()->vtkWidget()->devicePixelRatioF(), expected);
}

TEST_F(PickTest, ClickPlacesViewAlignedSliceThroughSphereCentre) {
  openSphereSeries();
  ui::DvrView& dvr = *window->dvrView();
  const QPoint at = dvrCentre();
  const picking::Ray ray = cameraRay(dvr, at);
  click(at);
  ASSERT_TRUE(window->lastPick().has_value());
  const picking::PickResult& r = window->lastPick()->result;
  ASSERT_TRUE(r.hit) << window->pickStatusText().toStdString();
  const Vec3 truth = nearestToCentre(ray);  // middle of the chord through a uniform sphere
  const Vec3 error = r.positionLps - truth;
  EXPECT_LT(acrossRay(error, ray), 0.5 * mmPerDevicePixel(dvr)) << "the pick is not on the clicked pixel's ray";
  EXPECT_LT(alongRay(error, ray), 1.5) << "the pick is not at the middle of the sphere along the ray";
  expectCrosshairsAt(*window, r.positionLps);
  ASSERT_TRUE(dvr.slice().shown());
  expectNear(dvr.slice().pointLps(), r.positionLps, 1e-9, "slice point");
  EXPECT_GT(dot(dvr.slice().normalLps(), dvr.viewDirection()), 1 - 1e-9) << "the slice does not face the viewer";
  EXPECT_TRUE(window->pickStatusText().contains("visible structure")) << window->pickStatusText().toStdString();
  EXPECT_TRUE(window->profilePlot()->hasProfile());
  saveArtifact(QString("pick_centre_dpr%1").arg(dvr.vtkWidget()->devicePixelRatioF()));
}

TEST_F(PickTest, OffCentreClickLandsOnTheClickedPixel) {
  openSphereSeries();
  ui::DvrView& dvr = *window->dvrView();
  // Far enough from the centre that mixing logical and device pixels misses by millimetres.
  const QPoint at = dvrCentre() + QPoint(45, -30);
  const picking::Ray ray = cameraRay(dvr, at);
  ASSERT_LT(core::norm(nearestToCentre(ray) - kSphere.centreLps), 0.8 * kSphere.radiusMm);
  click(at);
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
  const Vec3 error = window->lastPick()->result.positionLps - nearestToCentre(ray);
  EXPECT_LT(acrossRay(error, ray), 0.5 * mmPerDevicePixel(dvr));
  EXPECT_LT(alongRay(error, ray), 1.5);
}

TEST_F(PickTest, FrontToggleAndFirstHitPlaceThePointOnTheSurface) {
  openSphereSeries();
  const QPoint at = dvrCentre() + QPoint(20, 10);
  const picking::Ray ray = cameraRay(*window->dvrView(), at);
  const Vec3 surface = sphereEntry(ray);
  window->setPickFront(true);
  click(at);
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
  expectNear(window->lastPick()->result.positionLps, surface, 2.5, "wysiwyp front");

  window->setPickFront(false);
  window->setMethod(picking::Method::FirstHit);
  click(at + QPoint(0, 8));  // another spot: the same spot would hide the DVR
  const picking::Ray ray2 = cameraRay(*window->dvrView(), at + QPoint(0, 8));
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
  EXPECT_EQ(window->lastPick()->method, picking::Method::FirstHit);
  expectNear(window->lastPick()->result.positionLps, sphereEntry(ray2), 2.5, "first hit");
  expectCrosshairsAt(*window, window->lastPick()->result.positionLps);
}

TEST_F(PickTest, ClickOnEmptyAirSaysSoAndMovesNothing) {
  openSphereSeries();
  const QPoint at = dvrCentre();
  click(at);
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
  const Vec3 crosshair = window->mprView(render::PatientPlane::Axial)->crosshair();
  const Vec3 slicePoint = window->dvrView()->slice().pointLps();
  click({6, 6});  // the pane's corner: air or outside the volume
  ASSERT_TRUE(window->lastPick().has_value());
  EXPECT_FALSE(window->lastPick()->result.hit);
  EXPECT_FALSE(window->statusBar()->currentMessage().isEmpty());
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("nothing moved"))
      << window->statusBar()->currentMessage().toStdString();
  expectCrosshairsAt(*window, crosshair);
  expectNear(window->dvrView()->slice().pointLps(), slicePoint, 1e-12, "slice point");
  EXPECT_TRUE(window->dvrView()->volumeShown());
}

// Where the view-aligned slice shows air (the window draws it black) it is transparent: those
// pixels of the 3D view are the same with and without the slice, as if it were not there; the
// sphere's cut is drawn. Truth: the slice plane, the sphere and the grid's box, analytic, per
// pixel along the camera's ray (cameraRay).
TEST_F(PickTest, TheSliceIsTransparentWhereItShowsAir) {
  openSphereSeries();
  ui::DvrView& dvr = *window->dvrView();
  click(dvrCentre());
  ASSERT_TRUE(dvr.slice().shown());
  ASSERT_TRUE(dvr.volumeShown());
  window->renderAll();
  const QImage with = dvr.vtkWidget()->grabFramebuffer();
  const render::SlicePlane plane = dvr.slice().plane();
  dvr.hideSlice();
  window->renderAll();
  const QImage without = dvr.vtkWidget()->grabFramebuffer();
  dvr.showSlice(plane);
  saveArtifact("slice_transparent_in_air");
  const core::Grid g = sphereGrid();
  const double dpr = dvr.vtkWidget()->devicePixelRatioF();
  int air = 0, airSame = 0, disc = 0, discDrawn = 0;
  for (int y = with.height() / 5; y < with.height(); y += 3)
    for (int x = 0; x < with.width(); x += 3) {
      const picking::Ray ray = cameraRay(dvr, QPointF((x + 0.5) / dpr, (y + 0.5) / dpr));
      const Vec3 d = core::normalized(ray.direction);
      const Vec3 p = ray.originLps + (dot(plane.centreLps - ray.originLps, plane.normalLps) / dot(d, plane.normalLps)) * d;
      const Vec3 ijk = g.lpsToIndex(p);
      const bool inBox = ijk.x > 1 && ijk.y > 1 && ijk.z > 1 && ijk.x < g.dims[0] - 2 && ijk.y < g.dims[1] - 2 &&
                         ijk.z < g.dims[2] - 2;
      const double r = core::norm(p - kSphere.centreLps);
      const int grey = qGray(with.pixel(x, y)), greyWithout = qGray(without.pixel(x, y));
      if (inBox && r > kSphere.radiusMm + 3) {
        ++air;
        airSame += std::abs(grey - greyWithout) <= 6;
      } else if (r < kSphere.radiusMm - 3) {
        ++disc;
        discDrawn += std::abs(grey - greyWithout) > 30;
      }
    }
  ASSERT_GT(air, 200);
  ASSERT_GT(disc, 200);
  EXPECT_GT(airSame, 0.98 * air) << "the slice hides what is behind it where it shows air";
  EXPECT_GT(discDrawn, 0.9 * disc) << "the sphere's cut is not drawn";
}

TEST_F(PickTest, SecondClickOnTheSameSpotHidesThenShowsTheDvr) {
  openSphereSeries();
  ui::DvrView& dvr = *window->dvrView();
  const QPoint at = dvrCentre();
  click(at);
  ASSERT_TRUE(dvr.volumeShown());
  const Vec3 picked = window->lastPick()->result.positionLps;
  QTest::qWait(QApplication::doubleClickInterval() + 50);
  click(at);
  EXPECT_FALSE(dvr.volumeShown());
  EXPECT_TRUE(dvr.slice().shown()) << "the slice stays when the DVR hides";
  expectCrosshairsAt(*window, picked);
  saveArtifact(QString("dvr_hidden_dpr%1").arg(dvr.vtkWidget()->devicePixelRatioF()));
  QTest::qWait(QApplication::doubleClickInterval() + 50);
  click(at);
  EXPECT_TRUE(dvr.volumeShown());
  // The toolbar button / menu entry (shortcut H) toggles as well.
  QAction* hide = nullptr;
  for (QAction* a : window->findChildren<QAction*>())
    if (a->text().remove('&') == "Hide 3D Volume") hide = a;
  ASSERT_NE(hide, nullptr);
  EXPECT_EQ(hide->shortcut(), QKeySequence(Qt::Key_H));
  hide->trigger();
  EXPECT_FALSE(dvr.volumeShown());
  EXPECT_TRUE(hide->isChecked());
  hide->trigger();
  EXPECT_TRUE(dvr.volumeShown());
}

TEST_F(PickTest, WheelKeysAndDragMoveTheSliceAlongItsNormalAndPanesFollow) {
  openSphereSeries();
  ui::DvrView& dvr = *window->dvrView();
  click(dvrCentre());
  ASSERT_TRUE(dvr.slice().shown());
  const Vec3 start = dvr.slice().pointLps();
  const Vec3 normal = dvr.slice().normalLps();
  const double step = window->series()->minSpacingMm;
  QWidget* w = dvr.vtkWidget();

  QWheelEvent wheel(QPointF(dvrCentre()), QPointF(w->mapToGlobal(dvrCentre())), QPoint(), QPoint(0, 240),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(w, &wheel);
  expectNear(dvr.slice().pointLps(), start + (2 * step) * normal, 1e-9, "after two wheel notches");
  expectNear(dvr.slice().normalLps(), normal, 1e-12, "normal after wheel");
  expectCrosshairsAt(*window, dvr.slice().pointLps());

  QTest::keyClick(w, Qt::Key_PageDown);
  QTest::keyClick(w, Qt::Key_PageDown);
  QTest::keyClick(w, Qt::Key_PageDown);
  expectNear(dvr.slice().pointLps(), start - step * normal, 1e-9, "after three PageDown");
  expectCrosshairsAt(*window, dvr.slice().pointLps());

  // Shift+drag upwards pushes the slice away from the viewer.
  const Vec3 before = dvr.slice().pointLps();
  QTest::mousePress(w, Qt::LeftButton, Qt::ShiftModifier, dvrCentre());
  QMouseEvent move(QEvent::MouseMove, QPointF(dvrCentre() + QPoint(0, -40)), Qt::NoButton, Qt::LeftButton,
                   Qt::ShiftModifier);
  QApplication::sendEvent(w, &move);
  QTest::mouseRelease(w, Qt::LeftButton, Qt::ShiftModifier, dvrCentre() + QPoint(0, -40));
  const double moved = dot(dvr.slice().pointLps() - before, normal);
  EXPECT_GT(moved, 1.0);
  EXPECT_LT(core::norm(dvr.slice().pointLps() - before - moved * normal), 1e-9) << "a drag moves along the normal only";
  expectCrosshairsAt(*window, dvr.slice().pointLps());
  EXPECT_TRUE(window->lastPick().has_value()) << "the drag was not taken for a click";
}

TEST_F(PickTest, ScrollingAnMprPaneMovesTheOthersAndTheSlice) {
  openSphereSeries();
  click(dvrCentre());
  ui::MprView* axial = window->mprView(render::PatientPlane::Axial);
  const Vec3 before = axial->crosshair();
  QWidget* w = axial->vtkWidget();
  const QPoint centre(w->width() / 2, w->height() / 2);
  QWheelEvent wheel(QPointF(centre), QPointF(w->mapToGlobal(centre)), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(w, &wheel);
  const Vec3 after = axial->crosshair();
  ASSERT_GT(core::norm(after - before), 0.1) << "the axial pane did not scroll";
  EXPECT_NEAR(after.x, before.x, 1e-9);
  EXPECT_NEAR(after.y, before.y, 1e-9);
  expectCrosshairsAt(*window, after);
  expectNear(window->dvrView()->slice().pointLps(), after, 1e-9, "3D slice follows the MPR crosshair");

  // Window/level dragged in one pane applies to all.
  QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, centre);
  for (int i = 1; i <= 4; ++i) {
    QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(15 * i, 10 * i)), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(w, &move);
  }
  QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, centre + QPoint(60, 40));
  const render::WindowLevel wl = axial->windowLevel();
  for (auto plane : {render::PatientPlane::Coronal, render::PatientPlane::Sagittal}) {
    EXPECT_DOUBLE_EQ(window->mprView(plane)->windowLevel().window, wl.window);
    EXPECT_DOUBLE_EQ(window->mprView(plane)->windowLevel().level, wl.level);
  }
}

TEST_F(PickTest, DoubleClickMaximisesAPaneAndBack) {
  openSphereSeries();
  QWidget* w = window->dvrView()->vtkWidget();
  QTest::mouseDClick(w, Qt::LeftButton, Qt::NoModifier, dvrCentre());
  ASSERT_NE(window->maximisedPane(), nullptr);
  EXPECT_TRUE(window->dvrView()->isVisible());
  EXPECT_FALSE(window->mprView(render::PatientPlane::Axial)->isVisible());
  saveArtifact("dvr_maximised");
  QTest::mouseDClick(w, Qt::LeftButton, Qt::NoModifier, dvrCentre());
  EXPECT_EQ(window->maximisedPane(), nullptr);
  EXPECT_TRUE(window->mprView(render::PatientPlane::Axial)->isVisible());
}

}  // namespace
}  // namespace wstest
