// The picked plane as a 2D pane in the real workstation under Xvfb, on a cylinder written as
// a real DICOM series (phantom/) and loaded through the GUI: looking at the cylinder at a
// known angle to its axis and clicking it, the picked pane shows the ellipse the plane cuts
// (semi-axes r and r / cos(angle), measured from the pane's resliced image); the pane and the
// 3D view's slice are one plane and stay linked; slab from pick spans the pick's interval
// (and the cylinder's analytic chord), and the 3D view's slice thickens with the pane.
#include <QAction>
#include <QApplication>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <cmath>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>

#include "phantom/dicom_writer.h"
#include "phantom/model.h"
#include "render/view_slice.h"
#include "tests/ui/workstation_fixture.h"
#include "ui/views/mpr_view.h"
#include "ui/views/oblique_mpr.h"

namespace {

using core::Vec3;

// A cylinder along the patient's z axis, 500 HU in -1000 HU air, longer than the volume.
const Vec3 kCentre{3, -5, 20};
constexpr double kRadiusMm = 12;
constexpr double kAngleDeg = 50;  // between the viewing direction and the cylinder's axis

QString cylinderSeriesFolder() {
  static QTemporaryDir dir;
  static const QString folder = [] {
    try {
      core::Grid grid;
      grid.dims = {64, 64, 80};
      grid.spacingMm = {0.8, 0.8, 0.8};
      grid.originLps = kCentre - Vec3{0.4 * 63, 0.4 * 63, 0.4 * 79};
      phantom::Phantom p;
      p.backgroundValue = -1000;
      p.add(phantom::Cylinder{kCentre - Vec3{0, 0, 100}, kCentre + Vec3{0, 0, 100}, kRadiusMm}, 500, "cylinder");
      phantom::SeriesOptions options;
      options.seriesDescription = "Cylinder phantom";
      options.voxelize.supersample = 2;
      phantom::writeSeries(p, grid, options, (dir.path() + "/cylinder").toStdString());
      return dir.path() + "/cylinder";
    } catch (const std::exception& e) {
      ADD_FAILURE() << "cannot write the cylinder series: " << e.what();
      return QString();
    }
  }();
  return folder;
}

// The semi-axes (mm, major first) of the bright region of a 2D image, from its second
// moments: a filled ellipse with semi-axes a, b has variances a^2/4 and b^2/4 along them.
// Values are weighted between the image's darkest (0) and brightest (1), so partial-volume
// edges count by their share.
std::pair<double, double> ellipseSemiAxes(vtkImageData* image) {
  int e[6];
  double spacing[3], range[2];
  image->GetExtent(e);
  image->GetSpacing(spacing);
  image->GetScalarRange(range);
  double m0 = 0, mx = 0, my = 0, mxx = 0, myy = 0, mxy = 0;
  for (int j = e[2]; j <= e[3]; ++j)
    for (int i = e[0]; i <= e[1]; ++i) {
      const double w = std::clamp((image->GetScalarComponentAsDouble(i, j, 0, 0) - range[0]) / (range[1] - range[0]), 0.0, 1.0);
      const double x = i * spacing[0], y = j * spacing[1];
      m0 += w;
      mx += w * x;
      my += w * y;
      mxx += w * x * x;
      myy += w * y * y;
      mxy += w * x * y;
    }
  mx /= m0;
  my /= m0;
  const double cxx = mxx / m0 - mx * mx, cyy = myy / m0 - my * my, cxy = mxy / m0 - mx * my;
  const double mean = 0.5 * (cxx + cyy), spread = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  return {2 * std::sqrt(mean + spread), 2 * std::sqrt(mean - spread)};
}

class PickedPlaneTest : public wstest::WorkstationTest {
 protected:
  void openCylinder() {
    ASSERT_FALSE(cylinderSeriesFolder().isEmpty());
    bool opened = false;
    QObject scope;
    QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
    window->openFolder(cylinderSeriesFolder());
    ASSERT_TRUE(wstest::waitFor([&] { return opened; }, 60000)) << "loading timed out";
    window->setTransferFunction(wstest::faintTf());
    // Look at the cylinder's centre along a direction kAngleDeg from its axis.
    const double a = kAngleDeg * M_PI / 180;
    view = {0, std::sin(a), std::cos(a)};
    vtkCamera* camera = window->dvrView()->renderer()->GetActiveCamera();
    const Vec3 eye = kCentre - 400.0 * view;
    camera->SetFocalPoint(kCentre.x, kCentre.y, kCentre.z);
    camera->SetPosition(eye.x, eye.y, eye.z);
    camera->SetViewUp(1, 0, 0);
    camera->OrthogonalizeViewUp();
    window->dvrView()->renderer()->ResetCameraClippingRange();
    window->renderAll();
    QApplication::processEvents();
  }
  Vec3 view;
};

TEST_F(PickedPlaneTest, TheCylinderCutAtAKnownAngleShowsItsEllipse) {
  openCylinder();
  EXPECT_FALSE(window->slabFromPick(nullptr)) << "no pick yet";
  click(dvrCentre());
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit) << window->pickStatusText().toStdString();
  window->setPickedPlaneLayout(true);
  ui::MprView* pane = window->pickedView();
  ASSERT_TRUE(pane->isVisible());
  EXPECT_FALSE(window->mprView(render::PatientPlane::Axial)->isVisible());

  // One plane: the pane shows the 3D view's slice plane, normal = the viewing direction.
  const render::SlicePlane& slice = window->dvrView()->slice().plane();
  EXPECT_LT(norm(slice.normalLps - view), 1e-9);
  EXPECT_LT(norm(pane->frame().towardsViewerLps + slice.normalLps), 1e-12);
  EXPECT_LT(norm(pane->frame().upLps - slice.upLps), 1e-12);
  EXPECT_NEAR(dot(pane->crosshair() - slice.centreLps, slice.normalLps), 0, 1e-9);

  const auto [major, minor] = ellipseSemiAxes(pane->sliceImage());
  double spacing[3];
  pane->sliceImage()->GetSpacing(spacing);
  EXPECT_NEAR(minor, kRadiusMm, spacing[0]);
  EXPECT_NEAR(major, kRadiusMm / std::cos(kAngleDeg * M_PI / 180), spacing[0]);
  RecordProperty("ellipse_mm", std::to_string(major) + " x " + std::to_string(minor));
  saveArtifact("picked_plane_layout");

  // Scrolling the pane moves it along its own normal; the 3D view's slice and the patient
  // panes' crosshair follow.
  const Vec3 before = pane->crosshair();
  QTest::keyClick(pane->vtkWidget(), Qt::Key_PageUp);
  QApplication::processEvents();
  const Vec3 moved = pane->crosshair() - before;
  EXPECT_NEAR(dot(moved, view), pane->sliceStepMm(), 1e-9) << "forward = away from the viewer";
  EXPECT_LT(norm(cross(moved, view)), 1e-9);
  EXPECT_LT(norm(window->dvrView()->slice().plane().centreLps - pane->crosshair()), 1e-9);
  EXPECT_LT(norm(window->mprView(render::PatientPlane::Axial)->crosshair() - pane->crosshair()), 1e-9);
}

TEST_F(PickedPlaneTest, SlabFromPickSpansThePicksInterval) {
  openCylinder();
  click(dvrCentre());
  ASSERT_TRUE(window->lastPick() && window->lastPick()->wysiwyp.hit);
  const picking::PickResult& pick = window->lastPick()->wysiwyp;
  QString why;
  ASSERT_TRUE(window->slabFromPick(&why)) << why.toStdString();
  EXPECT_TRUE(window->pickedPlaneLayout());
  ui::MprView* pane = window->pickedView();
  const render::Slab slab = pane->slab();
  EXPECT_EQ(slab.mode, render::SlabMode::Mip);
  EXPECT_FALSE(pane->slabClamped());
  // The interval measured along the plane's normal (the view direction) ...
  EXPECT_NEAR(slab.thicknessMm, std::abs(dot(pick.backLps - pick.frontLps, view)), 1e-9);
  // ... is the interval's length (the centre pixel's ray is the view direction to < 0.1 deg) ...
  EXPECT_NEAR(slab.thicknessMm, norm(pick.backLps - pick.frontLps), 1e-3);
  // ... and the faint cylinder's chord along the ray: 2r / sin(angle to the axis).
  EXPECT_NEAR(slab.thicknessMm, 2 * kRadiusMm / std::sin(kAngleDeg * M_PI / 180), 1.5);
  // The plane sits in the middle of the interval, in the pane and in the 3D view.
  const Vec3 middle = 0.5 * (pick.frontLps + pick.backLps);
  EXPECT_NEAR(dot(pane->crosshair() - middle, view), 0, 1e-6);
  EXPECT_LT(norm(window->dvrView()->slice().plane().centreLps - pane->crosshair()), 1e-9);
  EXPECT_NE(pane->sliceText().find("MIP slab"), std::string::npos);
  saveArtifact("picked_plane_slab_from_pick");
}

// The fraction of a pane's slice image brighter than halfway between its darkest and
// brightest value, and of the 3D view's pixels brighter than mid-grey: the cylinder's share.
double brightShare(vtkImageData* image) {
  int e[6];
  double range[2];
  image->GetExtent(e);
  image->GetScalarRange(range);
  const double half = 0.5 * (range[0] + range[1]);
  size_t bright = 0, all = 0;
  for (int j = e[2]; j <= e[3]; ++j)
    for (int i = e[0]; i <= e[1]; ++i, ++all) bright += image->GetScalarComponentAsDouble(i, j, 0, 0) > half;
  return double(bright) / double(all);
}

// The 3D view's frame without its top fifth, where the corner annotations (whose study) are.
double brightShare(const QImage& image) {
  size_t bright = 0;
  const int top = image.height() / 5;
  for (int y = top; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) bright += qGray(image.pixel(x, y)) > 128;
  return double(bright) / (double(image.width()) * (image.height() - top));
}

// One plane, one slab: with the volume hidden, the 3D view's slice thickens as the picked pane
// does. Seen along a cylinder tilted 50 degrees, a slab over the pick's interval covers about
// twice the thin cut's area (the cut's ellipse smeared along the axis' projection); both views
// must grow by the same factor, and the pane's MIP is checked against analytic sampling in
// oblique_mpr_test.
TEST_F(PickedPlaneTest, TheSlabIsDrawnInThe3DViewToo) {
  openCylinder();
  click(dvrCentre());
  ASSERT_TRUE(window->lastPick() && window->lastPick()->wysiwyp.hit);
  window->setPickedPlaneLayout(true);
  window->dvrView()->setVolumeShown(false);
  ui::MprView* pane = window->pickedView();
  QVTKOpenGLNativeWidget* dvr = window->dvrView()->vtkWidget();
  window->renderAll();
  const double thinPane = brightShare(pane->sliceImage()), thin3d = brightShare(dvr->grabFramebuffer());
  ASSERT_TRUE(window->slabFromPick(nullptr));
  const render::Slab slab = window->dvrView()->slice().slab();
  EXPECT_EQ(slab.mode, pane->slab().mode);
  EXPECT_DOUBLE_EQ(slab.thicknessMm, pane->slab().thicknessMm);
  window->renderAll();
  const double slabPane = brightShare(pane->sliceImage()), slab3d = brightShare(dvr->grabFramebuffer());
  saveArtifact("picked_plane_slab_in_3d");
  ASSERT_GT(thinPane, 0);
  ASSERT_GT(thin3d, 0);
  const double paneGrowth = slabPane / thinPane, viewGrowth = slab3d / thin3d;
  RecordProperty("growth", std::to_string(paneGrowth) + " pane, " + std::to_string(viewGrowth) + " 3D");
  EXPECT_GT(paneGrowth, 1.5);
  EXPECT_NEAR(viewGrowth, paneGrowth, 0.1 * paneGrowth);
  // Back to thin in the pane: thin in 3D.
  pane->setSlab({0, render::SlabMode::Mip});
  EXPECT_EQ(window->dvrView()->slice().slab().thicknessMm, 0);
}

TEST_F(PickedPlaneTest, DoubleObliqueLayoutWithThePlanesIn3D) {
  openCylinder();
  click(dvrCentre());
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
  ui::ObliqueMpr* oblique = window->obliqueMpr();
  oblique->rotate(render::MprPane::Axial, 30);
  oblique->rotate(render::MprPane::Coronal, -20);
  oblique->outlinesAction()->setChecked(true);
  EXPECT_EQ(oblique->outlineCount(), 3);
  // The picked pane's crosshair lines are its cuts with the turned planes: in its plane and
  // in theirs.
  ui::MprView* picked = window->pickedView();
  for (const render::CrossLine& line : picked->crossLines()) {
    EXPECT_NEAR(dot(line.directionLps, picked->frame().towardsViewerLps), 0, 1e-12);
    double best = 1;
    for (auto p : {render::PatientPlane::Axial, render::PatientPlane::Coronal, render::PatientPlane::Sagittal})
      best = std::min(best, std::abs(dot(line.directionLps, window->mprView(p)->frame().towardsViewerLps)));
    EXPECT_NEAR(best, 0, 1e-12);
  }
  saveArtifact("double_oblique_layout");
  oblique->resetAction()->trigger();
  EXPECT_FALSE(oblique->frame().oblique());
}

}  // namespace
