// The panes on real scanner data: the GE head CT with 18.5 degrees of gantry tilt (the
// volume carries the tilt as a sheared direction). Needs ../shared/data; skips without it.
#include <QApplication>

#include "tests/support/test_data.h"
#include <QTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include <vtkImageData.h>

#include "io/series.h"
#include "tests/ui/mpr_test_support.h"
#include "ui/views/mpr_view.h"

namespace {

using core::Vec3;
using ui::MprView;
using render::PatientPlane;

// Continuous voxel index of an LPS point by Cramer's rule (independent of ui/).
Vec3 indexOf(const core::Grid& g, const Vec3& lps) {
  const auto& d = g.direction;
  const Vec3 r = lps - Vec3{g.originLps[0], g.originLps[1], g.originLps[2]};
  const Vec3 c0{d[0], d[3], d[6]}, c1{d[1], d[4], d[7]}, c2{d[2], d[5], d[8]};
  const double det = dot(c0, cross(c1, c2));
  return {dot(r, cross(c1, c2)) / det / g.spacingMm[0], dot(c0, cross(r, c2)) / det / g.spacingMm[1],
          dot(c0, cross(c1, r)) / det / g.spacingMm[2]};
}

// Trilinear interpolation of the io voxels at an LPS point (the reslice's job, redone here).
double trilinear(const io::Volume& v, const Vec3& lps) {
  const Vec3 f = indexOf(v.grid, lps);
  const auto& n = v.grid.dims;
  // The cell's lower corner; a point on the last voxel plane uses the cell below it.
  auto lower = [](double x, int64_t n) { return static_cast<int>(std::min<double>(std::floor(x), static_cast<double>(n - 2))); };
  const int i = lower(f.x, n[0]), j = lower(f.y, n[1]), k = lower(f.z, n[2]);
  const double fx = f.x - i, fy = f.y - j, fz = f.z - k;
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    const int ii = i + (c & 1), jj = j + ((c >> 1) & 1), kk = k + ((c >> 2) & 1);
    const int64_t at = ii + n[0] * (jj + n[1] * int64_t{kk});
    const double w = ((c & 1) ? fx : 1 - fx) * (((c >> 1) & 1) ? fy : 1 - fy) * (((c >> 2) & 1) ? fz : 1 - fz);
    sum += w * v.int16Voxels[static_cast<size_t>(at)];
  }
  return sum;
}

TEST(MprDataTest, TiltedHeadCtShowsTruePatientPlanes) {
  SIGHTLINE_REQUIRE_DISPLAY();
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/ct-ge-head-tilt");
  const std::string folder = testsupport::testData("dicom/ct-ge-head-tilt");
  const std::vector<io::SeriesInfo> series = io::scanFolder(folder);
  ASSERT_FALSE(series.empty());
  const std::shared_ptr<const io::Volume> volume = io::loadSeries(series.front());
  ASSERT_EQ(volume->type, core::VoxelType::Int16);
  const core::Grid& g = volume->grid;
  // The k column is sheared: not perpendicular to the i, j (image) plane.
  const Vec3 i{g.direction[0], g.direction[3], g.direction[6]}, j{g.direction[1], g.direction[4], g.direction[7]},
      k{g.direction[2], g.direction[5], g.direction[8]};
  ASSERT_GT(std::abs(dot(normalized(cross(i, j)), k)), 0.0);
  ASSERT_LT(std::abs(dot(normalized(cross(i, j)), k)), 0.99) << "expected a tilted (sheared) stack";

  for (PatientPlane plane : {PatientPlane::Axial, PatientPlane::Coronal, PatientPlane::Sagittal}) {
    MprView view(plane);
    view.resize(420, 420);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    const render::VtkVolume wrapped = mprtest::showVolume(view, volume);
    view.setWindowLevel(80, 40);  // brain
    // The crosshair at a voxel centre in the middle of the stack.
    const Vec3 centreIndex{g.dims[0] / 2.0, g.dims[1] / 2.0, std::floor(g.dims[2] / 2.0)};
    const Vec3 centre = Vec3{g.originLps[0], g.originLps[1], g.originLps[2]} +
                        core::mul(g.direction, {g.spacingMm[0] * centreIndex.x, g.spacingMm[1] * centreIndex.y, g.spacingMm[2] * centreIndex.z});
    view.setCrosshair(centre);
    mprtest::saveScreenshot(mprtest::grabPane(view), std::string("mpr_ct_tilt_") + render::planeName(plane));

    // Displayed values are the trilinear interpolation of the voxels at each pixel's LPS point.
    vtkImageData* image = view.sliceImage();
    ASSERT_NE(image, nullptr);
    double origin[3], spacing[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    const render::PlaneAxes axes = render::planeAxes(plane);
    int checked = 0;
    for (const Vec3& offsetMm : {Vec3{0, 0, 0}, Vec3{20, 10, 0}, Vec3{-25, 15, 0}, Vec3{10, -30, 0}}) {
      const Vec3 target = centre + offsetMm.x * axes.rightLps + offsetMm.y * axes.upLps;
      const int px = static_cast<int>(std::lround((dot(target, axes.rightLps) - origin[0]) / spacing[0]));
      const int py = static_cast<int>(std::lround((dot(target, axes.upLps) - origin[1]) / spacing[1]));
      const Vec3 pixelLps = dot(centre, axes.towardsViewerLps) * axes.towardsViewerLps +
                            (origin[0] + px * spacing[0]) * axes.rightLps + (origin[1] + py * spacing[1]) * axes.upLps;
      const Vec3 f = indexOf(g, pixelLps);
      if (f.x < 0 || f.y < 0 || f.z < 0 || f.x > g.dims[0] - 1 || f.y > g.dims[1] - 1 || f.z > g.dims[2] - 1) continue;
      ++checked;
      EXPECT_NEAR(image->GetScalarComponentAsDouble(px, py, 0, 0), trilinear(*volume, pixelLps), 0.5)
          << render::planeName(plane) << " offset " << offsetMm.x << "," << offsetMm.y;
    }
    EXPECT_GE(checked, 3);

    if (plane == PatientPlane::Axial) {
      // One axial step moves exactly one slice of the stack (k by 1) and no more.
      const Vec3 before = indexOf(g, view.crosshair());
      mprtest::sendKey(view, Qt::Key_PageUp);
      const Vec3 after = indexOf(g, view.crosshair());
      const double moved = std::max({std::abs(after.x - before.x), std::abs(after.y - before.y), std::abs(after.z - before.z)});
      EXPECT_NEAR(moved, 1.0, 1e-9);
    }
  }
}

}  // namespace
