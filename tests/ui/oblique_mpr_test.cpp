// Double-oblique MPR and slabs in the real panes under Xvfb: a rotation handle dragged with
// synthetic mouse events turns the other two planes by the angle the mouse swept about the
// crosshair (measured here from the camera alone), the three stay orthonormal and each pane
// scrolls along its own normal; a slab pane's image against render::PlaneReslice on the same
// plane and against the analytic field sampled along the normal.
#include <QAction>
#include <QApplication>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>

#include "render/plane_reslice.h"
#include "render/vtk_volume.h"
#include "tests/ui/mpr_test_support.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"
#include "ui/views/oblique_mpr.h"

namespace {

using core::Vec3;
using render::MprPane;
using render::PatientPlane;
using ui::MprView;

constexpr int kSize = 360;
constexpr double kFinestMm = 1.0;  // the test volume's smallest voxel spacing

// A smooth blob: trilinear interpolation of its voxels is within a fraction of a percent of
// the function, so the function itself is the slab's truth.
struct Blob {
  Vec3 centre{4, -6, 10};
  double sigmaMm = 7;
  double at(const Vec3& p) const {
    const Vec3 d = p - centre;
    return 1000 * std::exp(-dot(d, d) / (2 * sigmaMm * sigmaMm)) + 0.5 * d.x;  // the slope breaks symmetry
  }
};

std::shared_ptr<const io::Volume> blobVolume(const core::Grid& g, const Blob& blob) {
  auto volume = std::make_shared<io::Volume>();
  volume->grid = g;
  volume->type = core::VoxelType::Float32;
  volume->modality = "MR";
  volume->floatVoxels.resize(static_cast<size_t>(volume->voxelCount()));
  size_t n = 0;
  for (int64_t k = 0; k < g.dims[2]; ++k)
    for (int64_t j = 0; j < g.dims[1]; ++j)
      for (int64_t i = 0; i < g.dims[0]; ++i)
        volume->floatVoxels[n++] = static_cast<float>(blob.at(g.indexToLps({double(i), double(j), double(k)})));
  return volume;
}

double angleDeg(const Vec3& from, const Vec3& to, const Vec3& axis) {
  return std::atan2(dot(cross(from, to), axis), dot(from, to)) * 180 / M_PI;
}

class ObliqueMprTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SIGHTLINE_REQUIRE_DISPLAY();
    const core::Mat3 d = mprtest::multiply(mprtest::rotation({0, 0, 1}, 15), mprtest::rotation({1, 0, 0}, 10));
    grid = mprtest::geometry({64, 60, 56}, {kFinestMm, kFinestMm, 1.2}, d, blob.centre);
    volume = blobVolume(grid, blob);
    dvr = std::make_unique<ui::DvrView>();
    for (PatientPlane p : {PatientPlane::Axial, PatientPlane::Coronal, PatientPlane::Sagittal}) {
      bool exposed = false;
      auto view = mprtest::shownPane(p, kSize, kSize, &exposed);
      ASSERT_TRUE(exposed);
      data = mprtest::showVolume(*view, volume);
      panes.push_back(std::move(view));
    }
    oblique = std::make_unique<ui::ObliqueMpr>(std::array<MprView*, 3>{panes[0].get(), panes[1].get(), panes[2].get()},
                                               dvr.get(), nullptr);
    QApplication::processEvents();
  }
  void TearDown() override {
    oblique.reset();
    panes.clear();
    dvr.reset();
  }
  MprView& pane(MprPane p) { return *panes[static_cast<size_t>(p)]; }
  // The pane's crosshair in widget pixels, from its camera alone.
  QPointF centreOf(MprView& view) {
    return mprtest::lpsToPixel(view.renderer()->GetActiveCamera(), view.vtkWidget()->width(), view.vtkWidget()->height(),
                               view.crosshair());
  }
  // Drags a handle of `p` along an arc about the crosshair; returns the swept angle
  // (counter-clockwise on screen, degrees) of the integer mouse positions actually sent.
  double dragHandle(MprPane p, int handle, double degrees) {
    MprView& view = pane(p);
    const QPointF c = centreOf(view);
    const QPoint press = oblique->handlePosition(p, handle).toPoint();
    EXPECT_EQ(oblique->handleAt(p, press), handle);
    const double start = std::atan2(-(press.y() - c.y()), press.x() - c.x());
    const double radius = 150;
    QPoint at = press;
    mprtest::sendMouse(view, QEvent::MouseButtonPress, press, Qt::LeftButton, Qt::LeftButton);
    for (int step = 1; step <= 12; ++step) {
      const double a = start + (degrees * M_PI / 180) * step / 12;
      const double r = kRotationRadius(step, radius);
      at = QPoint(static_cast<int>(std::lround(c.x() + r * std::cos(a))), static_cast<int>(std::lround(c.y() - r * std::sin(a))));
      mprtest::sendMouse(view, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
    }
    // While the handle is held the turning panes reslice at half resolution (a draft) ...
    for (auto& other : panes)
      if (other.get() != &view) {
        EXPECT_DOUBLE_EQ(other->sliceImage()->GetSpacing()[0], 2 * kFinestMm);
      }
    mprtest::sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
    QApplication::processEvents();
    // ... and at the finest voxel spacing again once it is let go.
    for (auto& other : panes) EXPECT_DOUBLE_EQ(other->sliceImage()->GetSpacing()[0], kFinestMm);
    const double end = std::atan2(-(at.y() - c.y()), at.x() - c.x());
    double swept = (end - start) * 180 / M_PI;
    if (swept > 180) swept -= 360;
    if (swept < -180) swept += 360;
    return swept;
  }
  static double kRotationRadius(int step, double radius) {  // out from the handle to `radius`
    return render::kRotationHandleOffsetPx + (radius - render::kRotationHandleOffsetPx) * std::min(1.0, step / 4.0);
  }

  Blob blob;
  core::Grid grid;
  std::shared_ptr<const io::Volume> volume;
  render::VtkVolume data;
  std::unique_ptr<ui::DvrView> dvr;
  std::vector<std::unique_ptr<MprView>> panes;
  std::unique_ptr<ui::ObliqueMpr> oblique;
};

TEST_F(ObliqueMprTest, DraggingAHandleTurnsTheOtherPlanesByTheSweptAngle) {
  struct Case {
    MprPane pane;
    int handle;
    double degrees;
  };
  for (const Case& c : {Case{MprPane::Axial, 0, 30}, Case{MprPane::Coronal, 2, -25}, Case{MprPane::Sagittal, 1, 40}}) {
    std::array<Vec3, 3> before, beforeUp;
    for (size_t p = 0; p < 3; ++p) {
      before[p] = -1.0 * panes[p]->frame().towardsViewerLps;
      beforeUp[p] = panes[p]->frame().upLps;
    }
    const Vec3 crosshair = pane(c.pane).crosshair();
    const double swept = dragHandle(c.pane, c.handle, c.degrees);
    EXPECT_NEAR(swept, c.degrees, 2.0);  // the arc was sent as asked, to pixel rounding
    const size_t fixed = static_cast<size_t>(c.pane);
    // Counter-clockwise as seen in the pane: right-handed about the axis towards its viewer.
    const Vec3 axis = pane(c.pane).frame().towardsViewerLps;
    EXPECT_LT(norm(-1.0 * axis - before[fixed]), 1e-12) << "the dragged pane itself does not turn";
    for (size_t p = 0; p < 3; ++p) {
      if (p == fixed) continue;
      const Vec3 now = -1.0 * panes[p]->frame().towardsViewerLps;
      EXPECT_NEAR(angleDeg(before[p], now, axis), swept, 1e-6) << "pane " << p;
      // The up vector turns with the plane: the same rotation (Rodrigues, written here).
      const double t = swept * M_PI / 180;
      const Vec3& u = beforeUp[p];
      const Vec3 turned = std::cos(t) * u + std::sin(t) * cross(axis, u) + ((1 - std::cos(t)) * dot(axis, u)) * axis;
      EXPECT_LT(norm(turned - panes[p]->frame().upLps), 2e-8) << "pane " << p;  // 1e-6 degrees
      EXPECT_NEAR(norm(panes[p]->crosshair() - crosshair), 0, 1e-9) << "about the crosshair centre";
    }
    for (size_t p = 0; p < 3; ++p) {
      const render::PlaneAxes f = panes[p]->frame();
      EXPECT_NEAR(norm(f.rightLps), 1, 1e-12);
      EXPECT_NEAR(dot(f.rightLps, f.upLps), 0, 1e-12);
      EXPECT_LT(norm(cross(f.rightLps, f.upLps) - f.towardsViewerLps), 1e-12);
      for (size_t q = p + 1; q < 3; ++q)
        EXPECT_NEAR(dot(f.towardsViewerLps, panes[q]->frame().towardsViewerLps), 0, 1e-12) << p << " " << q;
    }
  }
  const auto shot = mprtest::saveScreenshot(mprtest::grabPane(pane(MprPane::Coronal)), "oblique_coronal");
  EXPECT_FALSE(shot.empty());
  mprtest::saveScreenshot(mprtest::grabPane(pane(MprPane::Sagittal)), "oblique_sagittal");

  // Each pane scrolls along its own (turned) normal, one slice of the grid along it.
  MprView& coronal = pane(MprPane::Coronal);
  const Vec3 before = coronal.crosshair();
  mprtest::sendKey(coronal, Qt::Key_PageUp);
  const Vec3 moved = coronal.crosshair() - before;
  EXPECT_NEAR(norm(cross(moved, coronal.frame().towardsViewerLps)), 0, 1e-9);
  EXPECT_NEAR(norm(moved), render::sliceStepMm(grid, coronal.scrollDirection()), 1e-9);

  oblique->reset();
  for (PatientPlane p : {PatientPlane::Axial, PatientPlane::Coronal, PatientPlane::Sagittal}) {
    const render::PlaneAxes expected = render::planeAxes(p), f = panes[static_cast<size_t>(p)]->frame();
    EXPECT_LT(norm(f.rightLps - expected.rightLps) + norm(f.upLps - expected.upLps), 1e-12);
  }
}

TEST_F(ObliqueMprTest, APressAwayFromTheHandlesStillSetsWindowLevel) {
  MprView& axial = pane(MprPane::Axial);
  const render::WindowLevel before = axial.windowLevel();
  const QPoint start(40, 300);
  ASSERT_LT(oblique->handleAt(MprPane::Axial, start), 0);
  mprtest::sendMouse(axial, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
  mprtest::sendMouse(axial, QEvent::MouseMove, start + QPoint(60, 0), Qt::NoButton, Qt::LeftButton);
  mprtest::sendMouse(axial, QEvent::MouseButtonRelease, start + QPoint(60, 0), Qt::LeftButton, Qt::NoButton);
  EXPECT_GT(axial.windowLevel().window, before.window);
  EXPECT_FALSE(oblique->frame().oblique());
}

TEST_F(ObliqueMprTest, TheThreePlanesAreOutlinedInThe3DView) {
  oblique->outlinesAction()->setChecked(true);
  EXPECT_EQ(oblique->outlineCount(), 3);
  oblique->outlinesAction()->setChecked(false);
  EXPECT_FALSE(oblique->outlinesShown());
}

// The pane's slab image, pixel by pixel, against PlaneReslice's (the one slab code path) on
// the same plane, and against the blob sampled every 0.05 mm along the normal.
void expectSlabImage(MprView& view, const render::VtkVolume& data, const Blob& blob, const render::Slab& slab) {
  vtkImageData* image = view.sliceImage();
  ASSERT_NE(image, nullptr);
  int extent[6];
  double origin[3], spacing[3];
  image->GetExtent(extent);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  const render::PlaneAxes f = view.frame();
  vtkMatrix4x4* toLps = view.sliceToLps();
  auto lpsOf = [&](double x, double y) {
    const double in[4] = {x, y, 0, 1};
    double out[4];
    toLps->MultiplyPoint(in, out);
    return Vec3{out[0], out[1], out[2]};
  };
  render::SlicePlane plane;
  plane.centreLps = lpsOf(origin[0] + 0.5 * (nx - 1) * spacing[0], origin[1] + 0.5 * (ny - 1) * spacing[1]);
  plane.normalLps = -1.0 * f.towardsViewerLps;
  plane.rightLps = f.rightLps;
  plane.upLps = f.upLps;
  plane.pixelMm = spacing[0];
  plane.width = nx;
  plane.height = ny;
  render::PlaneReslice reference;
  reference.setVolume(data);
  reference.setPlane(plane, slab);
  const render::SliceImage expected = reference.image();
  double worstReslice = 0, worstTruth = 0;
  int truthSamples = 0;
  const double range = 1000;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double shown = image->GetScalarComponentAsDouble(extent[0] + i, extent[2] + j, 0, 0);
      worstReslice = std::max(worstReslice, std::abs(shown - expected.at(i, ny - 1 - j)));
      const Vec3 centre = lpsOf(origin[0] + i * spacing[0], origin[1] + j * spacing[1]);
      // The truth where the whole slab lies well inside the voxel box.
      bool inside = true;
      std::vector<double> samples;
      const int n = static_cast<int>(std::ceil(slab.thicknessMm / 0.05));
      for (int s = 0; s <= n && inside; ++s) {
        const Vec3 p = centre + (-0.5 * slab.thicknessMm + slab.thicknessMm * s / n) * plane.normalLps;
        const Vec3 ijk = data.volume->grid.lpsToIndex(p);
        for (int a = 0; a < 3; ++a) inside = inside && ijk[a] > 1 && ijk[a] < data.volume->grid.dims[size_t(a)] - 2;
        samples.push_back(blob.at(p));
      }
      if (!inside) continue;
      double truth = 0;
      if (slab.mode == render::SlabMode::Mip) truth = *std::max_element(samples.begin(), samples.end());
      else if (slab.mode == render::SlabMode::MinIp) truth = *std::min_element(samples.begin(), samples.end());
      else {
        for (size_t s = 0; s < samples.size(); ++s) truth += (s == 0 || s + 1 == samples.size() ? 0.5 : 1.0) * samples[s];
        truth /= static_cast<double>(samples.size() - 1);
      }
      worstTruth = std::max(worstTruth, std::abs(shown - truth));
      ++truthSamples;
    }
  }
  EXPECT_LT(worstReslice, 1e-3) << "the pane and PlaneReslice are one code path";
  EXPECT_GT(truthSamples, nx * ny / 10);
  EXPECT_LT(worstTruth, 0.02 * range) << "sampled along the normal";
}

TEST_F(ObliqueMprTest, SlabPanesMatchPlaneResliceAndSamplingAlongTheNormal) {
  oblique->rotate(MprPane::Axial, 35);
  oblique->rotate(MprPane::Coronal, -20);  // double-oblique
  MprView& sagittal = pane(MprPane::Sagittal);
  for (render::SlabMode mode : {render::SlabMode::Mip, render::SlabMode::MinIp, render::SlabMode::Mean}) {
    const render::Slab slab{12, mode};
    sagittal.setSlab(slab);
    EXPECT_FALSE(sagittal.slabClamped());
    expectSlabImage(sagittal, data, blob, slab);
  }
  // Still a slab after scrolling (keys and wheel), at the new position.
  sagittal.setSlab({12, render::SlabMode::Mip});
  mprtest::sendKey(sagittal, Qt::Key_PageUp);
  mprtest::sendWheel(sagittal, QPoint(kSize / 2, kSize / 2), -240);
  EXPECT_EQ(sagittal.slab().thicknessMm, 12);
  expectSlabImage(sagittal, data, blob, {12, render::SlabMode::Mip});
  mprtest::saveScreenshot(mprtest::grabPane(sagittal), "oblique_slab_mip");
  EXPECT_NE(sagittal.sliceText().find("MIP slab 12.0 mm"), std::string::npos) << sagittal.sliceText();
}

TEST_F(ObliqueMprTest, SlabKeysAndAbsurdThicknessIsClampedWithANote) {
  MprView& axial = pane(MprPane::Axial);
  mprtest::sendKey(axial, Qt::Key_BracketRight);
  mprtest::sendKey(axial, Qt::Key_BracketRight);
  EXPECT_DOUBLE_EQ(axial.slab().thicknessMm, 4);
  mprtest::sendKey(axial, Qt::Key_S);
  EXPECT_EQ(axial.slab().mode, render::SlabMode::MinIp);
  mprtest::sendKey(axial, Qt::Key_BracketLeft);
  mprtest::sendKey(axial, Qt::Key_BracketLeft);
  mprtest::sendKey(axial, Qt::Key_BracketLeft);
  EXPECT_DOUBLE_EQ(axial.slab().thicknessMm, 0) << "never negative: thin";

  axial.setSlab({1e6, render::SlabMode::Mip});
  EXPECT_TRUE(axial.slabClamped());
  // The volume's extent along the axial normal, from its eight corners.
  double low = 1e300, high = -1e300;
  for (const Vec3& c : grid.cornersLps()) {
    low = std::min(low, c.z);
    high = std::max(high, c.z);
  }
  EXPECT_NEAR(axial.slab().thicknessMm, high - low, 1e-9);
  EXPECT_NE(axial.sliceText().find("clamped"), std::string::npos);
  EXPECT_NE(axial.sliceImage(), nullptr);
}

TEST(ObliqueMprNoVolumeTest, NothingHappensWithoutASeries) {
  SIGHTLINE_REQUIRE_DISPLAY();
  ui::DvrView dvr;
  MprView a(PatientPlane::Axial), c(PatientPlane::Coronal), s(PatientPlane::Sagittal);
  ui::ObliqueMpr oblique({&a, &c, &s}, &dvr, nullptr);
  a.resize(kSize, kSize);
  a.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&a));
  EXPECT_LT(oblique.handleAt(MprPane::Axial, oblique.handlePosition(MprPane::Axial, 0)), 0);
  mprtest::sendKey(a, Qt::Key_BracketRight);
  mprtest::sendKey(a, Qt::Key_S);
  a.setSlab({1e6, render::SlabMode::Mip});
  EXPECT_FALSE(a.slabClamped());
  oblique.outlinesAction()->setChecked(true);
  EXPECT_EQ(oblique.outlineCount(), 0);
  EXPECT_EQ(a.sliceImage(), nullptr);
}

}  // namespace
