// The spec's hard cases (picking-spec.md, "Hard cases that must stay numerically stable").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/picking/picking_fixture.h"

using namespace picking;
using picking_test::cubeGrid;
using picking_test::sceneOf;
using picking_test::stepTf;

namespace {

phantom::Voxels sphereVolume(double radiusMm = 10, core::VoxelType type = core::VoxelType::Int16) {
  phantom::Phantom p;
  p.add(phantom::Sphere{{0, 0, 0}, radiusMm}, 1000, "sphere");
  return picking_test::voxelize(p, cubeGrid(48, 1.0), type);
}

void expectSane(const PickResult& r) {
  ASSERT_TRUE(std::isfinite(r.finalOpacity));
  EXPECT_GE(r.finalOpacity, 0.0);
  EXPECT_LE(r.finalOpacity, 1.0);
  if (!r.hit) return;
  for (double s : {r.s, r.sFront, r.sCentre, r.sBack}) ASSERT_TRUE(std::isfinite(s));
  EXPECT_GE(r.s, r.sEnter);
  EXPECT_LE(r.s, r.sExit);
  EXPECT_GE(r.jump, 0.0);
  EXPECT_LE(r.jump, 1.0 + 1e-12);
}

}  // namespace

TEST(HardCases, FullyOpaqueTfSaturatesAtTheEntry) {
  const auto v = sphereVolume();
  TransferFunction tf;
  tf.scalarOpacity.points = {{-5000, 1.0}, {5000, 1.0}};
  const Picker picker(sceneOf(v, tf, 0.25));
  PickOptions o;
  o.position = Position::Front;
  const PickResult r = picker.pick({{-100, 1, 2}, {1, 0.01, 0}}, o);
  expectSane(r);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.finalOpacity, 1.0);
  EXPECT_NEAR(r.s, r.sEnter, 0.25);  // within a step: where sample 0 sits is sampling.h's choice
  EXPECT_NEAR(r.jump, 1.0, 1e-12);
}

TEST(HardCases, FullyTransparentTfSeesNothing) {
  const auto v = sphereVolume();
  TransferFunction tf;
  tf.scalarOpacity.points = {{-5000, 0.0}, {5000, 0.0}};
  const Picker picker(sceneOf(v, tf));
  for (Method m : {Method::Wysiwyp, Method::FirstHit, Method::MaxContribution}) {
    PickOptions o;
    o.method = m;
    const PickResult r = picker.pick({{0, 0, -100}, {0, 0, 1}}, o);
    EXPECT_FALSE(r.hit) << methodName(m);
    EXPECT_EQ(r.reason, MissReason::NothingVisible) << methodName(m);
  }
}

// A narrow spike at 500 HU on a 0/1000 HU sphere: only the surface layer is visible.
TEST(HardCases, NarrowSpikeTfPicksTheIsosurface) {
  const auto v = sphereVolume();
  TransferFunction tf;
  tf.scalarOpacity.points = {{0, 0}, {480, 0}, {500, 0.9}, {520, 0}, {2000, 0}};
  const Picker picker(sceneOf(v, tf, 0.1));
  const PickResult r = picker.pick({{0, 0, -100}, {0, 0, 1}});
  expectSane(r);
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.centreLps.z, -10.0, 0.75);
}

// h/u = 1e-4: each sample is nearly transparent, yet the slab's total opacity is the
// closed form 1 - (1 - a)^(L/u) and the pick is on the sphere.
TEST(HardCases, TinyStepsAgainstUnitDistanceKeepTheClosedForm) {
  phantom::Phantom p;
  p.add(phantom::Box{{-100, -100, -5}, {100, 100, 5}}, 1000, "slab");  // 10 mm thick, beyond the box in x, y
  const auto v = picking_test::voxelize(p, cubeGrid(48, 1.0), core::VoxelType::Int16, 1);
  TransferFunction tf = stepTf(500, 0.999);
  tf.opacityUnitDistanceMm = 1000;
  const Picker picker(sceneOf(v, tf, 0.1));
  const PickResult r = picker.pick({{0.3, 0.2, -100}, {0, 0, 1}});
  expectSane(r);
  ASSERT_TRUE(r.hit);
  // Voxel centres at z = -4.5..4.5 hold 1000; trilinear crosses 500 at z = +-5.
  const double lengthMm = 10.0;
  // Sampling resolves the length to one 0.1 mm step: dA/dL = 0.0065 per mm here.
  EXPECT_NEAR(r.finalOpacity, 1 - std::pow(1 - 0.999, lengthMm / 1000), 7e-4);
  EXPECT_NEAR(r.centreLps.z, 0.0, 0.5);
}

TEST(HardCases, VeryShortRayThroughACorner) {
  const auto v = sphereVolume();
  TransferFunction tf;
  tf.scalarOpacity.points = {{-5000, 0.5}, {5000, 0.5}};
  const Picker picker(sceneOf(v, tf, 0.5));
  // Cuts the corner at (23.5, 23.5, 23.5) about 1.2 mm deep: 3 samples.
  const Ray ray{{22.5 - 10, 23.5 + 10, 23.5}, {1, -1, 0}};
  for (Method m : {Method::Wysiwyp, Method::FirstHit, Method::Threshold, Method::Isovalue, Method::MaxValue,
                   Method::MaxContribution}) {
    PickOptions o;
    o.method = m;
    const PickResult r = picker.pick(ray, o);
    expectSane(r);
    EXPECT_LT(r.samples, 5);
    EXPECT_GT(r.samples, 0);
  }
}

TEST(HardCases, RayInAFacePlaneAndGrazingAnEdge) {
  const auto v = sphereVolume();
  TransferFunction tf;
  tf.scalarOpacity.points = {{-5000, 0.3}, {5000, 0.3}};
  const Picker picker(sceneOf(v, tf));
  const PickResult inFace = picker.pick({{-50, -23.5, 3}, {1, 0, 0}});
  expectSane(inFace);
  EXPECT_TRUE(inFace.hit);
  EXPECT_NEAR(inFace.sExit - inFace.sEnter, 47.0, 1e-9);
  const PickResult edge = picker.pick({{13.5, -33.5, 0}, {1, 1, 0}});  // touches x=23.5, y=-23.5
  expectSane(edge);
  EXPECT_NEAR(edge.sExit - edge.sEnter, 0.0, 1e-9);
  EXPECT_LE(edge.samples, 1);
}

// A camera inside the volume, in front of the sphere: the ray starts at the camera.
TEST(HardCases, CameraInsideTheVolume) {
  const auto v = sphereVolume();
  const Picker picker(sceneOf(v, stepTf(500, 0.9)));
  PickOptions o;
  o.position = Position::Front;
  const PickResult r = picker.pick({{0, 0, -18}, {0, 0, 1}}, o);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.sEnter, 0.0);
  EXPECT_NEAR(r.positionLps.z, -10.0, 1.0);
  // Inside the sphere itself: the sphere is visible from the first sample.
  const PickResult inside = picker.pick({{0, 0, 0}, {0, 0, 1}}, o);
  ASSERT_TRUE(inside.hit);
  EXPECT_NEAR(inside.s, 0.0, 0.5);  // within a step of the camera
}

// NaN and Inf voxels are transparent; the sphere behind them is still found.
TEST(HardCases, NonFiniteVoxelsAreTransparent) {
  auto v = sphereVolume(10, core::VoxelType::Float32);
  const int n = 48;
  for (int k = 0; k < 8; ++k)
    for (int j = 20; j < 28; ++j)
      for (int i = 20; i < 28; ++i)
        v.floatVoxels[i + n * (j + n * k)] = (i + j) % 2 ? std::numeric_limits<float>::quiet_NaN()
                                                         : std::numeric_limits<float>::infinity();
  v.floatVoxels[24 + n * (24 + n * 30)] = -std::numeric_limits<float>::infinity();  // inside the sphere
  const Picker picker(sceneOf(v, stepTf(500, 0.9)));
  for (Method m : {Method::Wysiwyp, Method::FirstHit, Method::Threshold, Method::Isovalue, Method::MaxValue,
                   Method::MaxContribution}) {
    PickOptions o;
    o.method = m;
    o.position = Position::Front;
    const PickResult r = picker.pick({{0.2, 0.1, -60}, {0, 0, 1}}, o);
    expectSane(r);
    ASSERT_TRUE(r.hit) << methodName(m);
    EXPECT_TRUE(std::isfinite(r.maxValue));
    if (m != Method::MaxValue) {
      EXPECT_NEAR(r.positionLps.z, -10.0, 1.5) << methodName(m);
    }
  }
}

TEST(HardCases, HugeValuesStayFinite) {
  auto v = sphereVolume(10, core::VoxelType::Float32);
  for (float& x : v.floatVoxels) x = x > 0 ? 3e38f : -3e38f;
  const Picker picker(sceneOf(v, stepTf(0, 0.8)));
  const PickResult r = picker.pick({{0, 0, -60}, {0, 0, 1}});
  expectSane(r);
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.sCentre, 60.0, 11.0);
}

// 0.3 x 0.3 x 5 mm voxels on a rotated grid: an ellipsoid's in-plane surface along rays in
// the slice plane, and a flat slab crossed obliquely.
TEST(HardCases, StronglyAnisotropicObliqueVolume) {
  const Mat3 dir = picking_test::rotation({0.3, 1, 0.5}, 40);
  core::Grid g;
  g.dims = {134, 134, 9};
  g.spacingMm = {0.3, 0.3, 5.0};
  g.direction = dir;
  g.originLps = Vec3{} - mul(dir, {0.3 * 66.5, 0.3 * 66.5, 5.0 * 4});
  phantom::Phantom p;
  phantom::Ellipsoid e;
  e.frame.axes = dir;
  e.radiiMm = {12, 8, 100};  // long along the slice axis: in-plane cross-section an ellipse
  p.add(e, 1000, "ellipsoid");
  const auto v = picking_test::voxelize(p, g);
  const Picker picker(sceneOf(v, stepTf(500, 0.95), 0.2));
  PickOptions o;
  o.position = Position::Front;
  const Vec3 u = mul(dir, {1, 0, 0}), w = mul(dir, {0, 1, 0}), k = mul(dir, {0, 0, 1});
  for (double angle = 0; angle < 360; angle += 30) {
    const double a = angle * std::acos(-1.0) / 180;
    const Vec3 d = std::cos(a) * u + std::sin(a) * w;
    const Ray ray{Vec3{} - 40.0 * d + 2.0 * k, d};
    const auto spans = phantom::intersect(e, ray);
    ASSERT_FALSE(spans.empty());
    const PickResult r = picker.pick(ray, o);
    ASSERT_TRUE(r.hit) << angle;
    EXPECT_NEAR(r.s, spans.front().entryMm, 0.6) << angle;
  }
}

// Scenes that cannot be sampled are refused with an exception, never a hang or a crash.
TEST(HardCases, UnsampleableScenesAreRefused) {
  const auto v = sphereVolume();
  Scene s = sceneOf(v, stepTf(500, 0.9), 0.0);
  EXPECT_THROW(Picker{s}, std::invalid_argument);
  s.sampleDistanceMm = NAN;
  EXPECT_THROW(Picker{s}, std::invalid_argument);
  s.sampleDistanceMm = 1e-300;  // 1e302 samples per ray
  const Picker tiny(s);
  EXPECT_THROW(tiny.pick({{0, 0, -60}, {0, 0, 1}}), std::invalid_argument);
  s.sampleDistanceMm = 0.5;
  s.volume.grid.direction = {1, 0, 0, 0, 1, 0, 0, 0, 0};
  EXPECT_THROW(Picker{s}, std::invalid_argument);
  s.volume.grid.direction = kIdentity3;
  s.volume.voxels = nullptr;
  EXPECT_THROW(Picker{s}, std::invalid_argument);
}
