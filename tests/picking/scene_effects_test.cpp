// Scene effects the picker must simulate: gradient opacity, maximum intensity, cropping,
// clip planes, nearest interpolation; and neighbourhood picks at a pixel.
#include <gtest/gtest.h>

#include "tests/picking/picking_fixture.h"

using namespace picking;
using picking_test::cubeGrid;
using picking_test::sceneOf;
using picking_test::stepTf;

namespace {

phantom::Phantom twoSpheres() {
  phantom::Phantom p;
  p.add(phantom::Sphere{{0, 0, -12}, 6}, 800, "front");
  p.add(phantom::Sphere{{0, 0, 12}, 6}, 1500, "back");
  return p;
}

}  // namespace

// A homogeneous volume has no gradient: with gradient opacity nothing is visible.
TEST(SceneEffects, GradientOpacityHidesHomogeneousRegions) {
  phantom::Phantom p;
  p.backgroundValue = 1000;
  const auto uniform = picking_test::voxelize(p, cubeGrid(24, 1.0));
  TransferFunction tf = stepTf(500, 0.9);
  tf.gradientOpacity.points = {{0, 0.0}, {50, 0.0}, {100, 1.0}};  // HU per mm
  Scene scene = sceneOf(uniform, tf);
  EXPECT_TRUE(Picker(scene).pick({{0, 0, -50}, {0, 0, 1}}).hit);
  scene.gradientOpacity = true;
  const PickResult r = Picker(scene).pick({{0, 0, -50}, {0, 0, 1}});
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.reason, MissReason::NothingVisible);
  EXPECT_EQ(r.finalOpacity, 0.0);
}

// With gradient opacity a solid sphere shows its surface only: the first interval lies on
// the front surface, light passes the interior, and the back surface is seen too.
TEST(SceneEffects, GradientOpacityShowsSurfaces) {
  phantom::Phantom p;
  p.add(phantom::Sphere{{0, 0, 0}, 10}, 1000, "sphere");
  const auto v = picking_test::voxelize(p, cubeGrid(40, 1.0));
  TransferFunction tf = stepTf(0, 0.4, 200);  // 0.4 for every value in the sphere and around it
  tf.gradientOpacity.points = {{0, 0.0}, {100, 0.0}, {300, 1.0}};
  Scene scene = sceneOf(v, tf, 0.25);
  scene.gradientOpacity = true;
  PickOptions o;
  o.position = Position::Centre;
  o.wantProfile = true;
  const PickResult r = Picker(scene).pick({{0.3, 0.2, -40}, {0, 0, 1}}, o);
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.centreLps.z, -10.0, 1.0);
  ASSERT_GE(r.profile->intervals.size(), 2u);
  EXPECT_NEAR(0.5 * (r.profile->intervals.back().s0 + r.profile->intervals.back().s1), 50.0, 1.5);
}

TEST(SceneEffects, MaximumIntensityPicksTheMaximumValueSample) {
  const auto v = picking_test::voxelize(twoSpheres(), cubeGrid(48, 1.0));
  TransferFunction tf;
  tf.scalarOpacity.points = {{0, 0}, {500, 0.2}, {2000, 0.6}};
  Scene scene = sceneOf(v, tf);
  scene.blend = BlendMode::MaximumIntensity;
  const Picker picker(scene);
  const Ray ray{{0.2, 0.1, -60}, {0, 0, 1}};
  for (Method m : {Method::Wysiwyp, Method::FirstHit, Method::MaxValue, Method::MaxContribution}) {
    PickOptions o;
    o.method = m;
    const PickResult r = picker.pick(ray, o);
    ASSERT_TRUE(r.hit) << methodName(m);
    EXPECT_EQ(r.maxValue, 1500);
    EXPECT_GT(r.positionLps.z, 6.0) << methodName(m);  // inside the back sphere
    EXPECT_LT(r.positionLps.z, 18.0) << methodName(m);
    EXPECT_NEAR(r.finalOpacity, 0.2 + 0.4 * 1000 / 1500, 1e-12);  // the TF at the maximum, uncorrected
  }
  PickOptions threshold;
  threshold.method = Method::Threshold;  // the one visible sample's 0.47 stays below 0.5
  EXPECT_EQ(picker.pick(ray, threshold).reason, MissReason::ThresholdNotReached);
}

TEST(SceneEffects, CroppingAndClipPlanesRemoveTheFrontSphere) {
  const auto v = picking_test::voxelize(twoSpheres(), cubeGrid(48, 1.0));
  Scene scene = sceneOf(v, stepTf(500, 0.9));
  PickOptions o;
  o.position = Position::Front;
  const Ray ray{{0.2, 0.1, -60}, {0, 0, 1}};
  EXPECT_NEAR(Picker(scene).pick(ray, o).positionLps.z, -18.0, 1.0);
  scene.croppingIndex = std::array<double, 6>{0, 47, 0, 47, 23.5, 47};  // keeps z >= 0 mm
  EXPECT_NEAR(Picker(scene).pick(ray, o).positionLps.z, 6.0, 1.0);
  scene.croppingIndex.reset();
  scene.clipPlanes.push_back({{0, 0, -3}, {0, 0, 1}});  // keeps z >= -3 mm
  const PickResult r = Picker(scene).pick(ray, o);
  EXPECT_NEAR(r.positionLps.z, 6.0, 1.0);
  EXPECT_NEAR(r.sEnter, 57.0, 1e-9);
}

TEST(SceneEffects, NearestInterpolationSnapsToVoxels) {
  const auto v = picking_test::voxelize(twoSpheres(), cubeGrid(48, 1.0), core::VoxelType::Int16, 1);
  Scene scene = sceneOf(v, stepTf(500, 0.9), 0.1);
  scene.interpolation = Interpolation::Nearest;
  PickOptions o;
  o.method = Method::FirstHit;
  const PickResult r = Picker(scene).pick({{0.2, 0.1, -60}, {0, 0, 1}}, o);
  ASSERT_TRUE(r.hit);
  // Voxel centres at half-integers: the first inside centre is z = -17.5, owning [-18, -17].
  EXPECT_NEAR(r.positionLps.z, -18.0, 0.1 + 1e-9);
}

// A thin opaque wire in front of a sphere, hit by one row of a 3 x 3 bundle: the wire's
// hits are outliers and the pick lands on the sphere.
TEST(Neighbourhood, RejectsAThinOccluderSeenByAMinorityOfRays) {
  phantom::Phantom p;
  p.add(phantom::Sphere{{0, 0, 8}, 10}, 1000, "sphere");
  p.add(phantom::Cylinder{{-20, 0, -10}, {20, 0, -10}, 0.5}, 1000, "wire");
  core::Grid g = cubeGrid(100, 0.5);
  const auto v = picking_test::voxelize(p, g);
  const Picker picker(sceneOf(v, stepTf(500, 0.95), 0.25));
  Camera cam;
  cam.positionLps = {0, 0, -60};
  cam.focalPointLps = {0, 0, 0};
  cam.viewUp = {0, -1, 0};
  cam.parallel = true;
  cam.parallelScaleMm = 50;  // 100 px high: 1 px = 1 mm
  PickOptions o;
  o.position = Position::Front;
  const PickResult single = pickAtPixel(picker, cam, 100, 100, 50, 50, o);
  ASSERT_TRUE(single.hit);
  EXPECT_NEAR(single.positionLps.z, -10.5, 0.75);  // the wire
  o.neighbourhoodSize = 3;
  o.neighbourhoodSpacingPx = 2;
  const PickResult bundle = pickAtPixel(picker, cam, 100, 100, 50, 50, o);
  ASSERT_TRUE(bundle.hit);
  EXPECT_EQ(bundle.neighbourhoodRays, 9);
  EXPECT_EQ(bundle.neighbourhoodInliers, 6);
  EXPECT_GT(bundle.positionLps.z, -3.0);  // on the sphere's front (z = -2 on axis, a bit deeper off it)
  EXPECT_LT(bundle.positionLps.z, 0.0);
}
