// Pane geometry without widgets: radiological screen axes, orientation letters, slice step.
#include <gtest/gtest.h>

#include <cmath>

#include "io/volume.h"
#include "render/mpr_geometry.h"
#include "render/window_level.h"

namespace {

using core::Vec3;
using render::PatientPlane;

void expectVec(const Vec3& actual, const Vec3& expected) {
  EXPECT_NEAR(actual.x, expected.x, 1e-12);
  EXPECT_NEAR(actual.y, expected.y, 1e-12);
  EXPECT_NEAR(actual.z, expected.z, 1e-12);
}

TEST(MprGeometry, PanesFollowTheRadiologicalConvention) {
  // LPS: +x left, +y posterior, +z superior.
  const render::PlaneAxes axial = render::planeAxes(PatientPlane::Axial);
  expectVec(axial.rightLps, {1, 0, 0});   // screen right = patient left
  expectVec(axial.upLps, {0, -1, 0});     // anterior up
  const render::PlaneAxes coronal = render::planeAxes(PatientPlane::Coronal);
  expectVec(coronal.rightLps, {1, 0, 0});
  expectVec(coronal.upLps, {0, 0, 1});    // superior up
  const render::PlaneAxes sagittal = render::planeAxes(PatientPlane::Sagittal);
  expectVec(sagittal.rightLps, {0, 1, 0});  // anterior on screen left
  expectVec(sagittal.upLps, {0, 0, 1});
  for (PatientPlane p : {PatientPlane::Axial, PatientPlane::Coronal, PatientPlane::Sagittal}) {
    const render::PlaneAxes a = render::planeAxes(p);
    expectVec(cross(a.rightLps, a.upLps), a.towardsViewerLps);  // a right-handed screen
  }
  // Axial seen from the feet, coronal from the front, sagittal from the patient's left.
  expectVec(axial.towardsViewerLps, {0, 0, -1});
  expectVec(coronal.towardsViewerLps, {0, -1, 0});
  expectVec(sagittal.towardsViewerLps, {1, 0, 0});
}

TEST(MprGeometry, OrientationLettersNameTheStrongestDirectionsFirst) {
  EXPECT_EQ(render::orientationLetters({1, 0, 0}), "L");
  EXPECT_EQ(render::orientationLetters({-1, 0, 0}), "R");
  EXPECT_EQ(render::orientationLetters({0, -2, 0}), "A");
  EXPECT_EQ(render::orientationLetters({0, 1, 0}), "P");
  EXPECT_EQ(render::orientationLetters({0, 0, 1}), "S");
  EXPECT_EQ(render::orientationLetters({0, 0, -1}), "I");
  const double c = std::cos(30 * M_PI / 180), s = std::sin(30 * M_PI / 180);
  EXPECT_EQ(render::orientationLetters({c, -s, 0}), "LA");
  EXPECT_EQ(render::orientationLetters({-s, 0, -c}), "IR");
  EXPECT_EQ(render::orientationLetters({0.05, 0, 1}), "S");  // under 10 degrees: left out
}

TEST(MprGeometry, SliceStepIsTheDistanceBetweenVoxelPlanes) {
  core::Grid grid;
  grid.dims = {64, 64, 40};
  grid.spacingMm = {0.8, 0.9, 2.5};
  EXPECT_DOUBLE_EQ(render::sliceStepMm(grid, {0, 0, 1}), 2.5);
  EXPECT_DOUBLE_EQ(render::sliceStepMm(grid, {0, -1, 0}), 0.9);
  EXPECT_DOUBLE_EQ(render::sliceStepMm(grid, {1, 0, 0}), 0.8);
  EXPECT_EQ(render::sliceAxis(grid, {0, 0, 1}), 2);
  // Gantry tilt: slices 2.5 mm apart along the tilted k axis lie 2.5 cos(t) apart along z.
  const double t = 18.5 * M_PI / 180;
  grid.direction = {1, 0, 0, 0, 1, std::sin(t), 0, 0, std::cos(t)};
  EXPECT_NEAR(render::sliceStepMm(grid, {0, 0, 1}), 2.5 * std::cos(t), 1e-12);
  // A sagittal acquisition (i along -y, j along -z, k along +x): axial steps cross j.
  grid.direction = {0, 0, 1, -1, 0, 0, 0, -1, 0};
  EXPECT_DOUBLE_EQ(render::sliceStepMm(grid, {0, 0, 1}), 0.9);
  EXPECT_EQ(render::sliceAxis(grid, {0, 0, 1}), 1);
  EXPECT_DOUBLE_EQ(render::sliceStepMm(grid, {1, 0, 0}), 2.5);
}

TEST(WindowLevel, CtPresetsAndDataDrivenDefault) {
  const auto& presets = render::ctWindowLevelPresets();
  ASSERT_EQ(presets.size(), 4u);
  EXPECT_EQ(presets[0].name, "brain");
  EXPECT_EQ(presets[1].name, "bone");
  EXPECT_EQ(presets[2].name, "lung");
  EXPECT_EQ(presets[3].name, "abdomen");
  EXPECT_LT(presets[2].windowLevel.level, -400);  // lung: centred on aerated tissue
  EXPECT_GT(presets[1].windowLevel.window, 1000);  // bone: wide

  io::Volume ct;
  ct.modality = "CT";
  ct.grid.dims = {2, 2, 2};
  ct.int16Voxels.assign(8, -1000);
  EXPECT_DOUBLE_EQ(render::defaultWindowLevel(ct).window, presets[3].windowLevel.window);

  // Not CT: the 1st..99th percentile. Values 0..9999 uniformly -> about 100..9899.
  io::Volume mr;
  mr.modality = "MR";
  mr.type = core::VoxelType::Float32;
  mr.grid.dims = {100, 100, 1};
  for (int i = 0; i < 10000; ++i) mr.floatVoxels.push_back(static_cast<float>(i));
  const render::WindowLevel wl = render::defaultWindowLevel(mr);
  EXPECT_NEAR(wl.level - 0.5 * wl.window, 100, 2);
  EXPECT_NEAR(wl.level + 0.5 * wl.window, 9899, 2);

  mr.floatVoxels.assign(10000, 7.0f);  // constant: still a valid (positive) window
  EXPECT_GT(render::defaultWindowLevel(mr).window, 0);
  EXPECT_DOUBLE_EQ(render::defaultWindowLevel(mr).level, 7.0);
}

}  // namespace
