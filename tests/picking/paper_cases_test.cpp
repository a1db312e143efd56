// The source paper's motivating cases, on voxelized analytic phantoms whose exact surface
// positions along the ray are the ground truth.
#include <gtest/gtest.h>

#include "tests/picking/picking_fixture.h"

using namespace picking;
using picking_test::cubeGrid;
using picking_test::sceneOf;

namespace {

// Tolerance for a surface found on 1 mm voxels (partial volume, trilinear) at 0.5 mm steps.
constexpr double kSurfaceTolMm = 1.0;

double entryOf(const phantom::Phantom& p, const std::string& name, const Ray& ray) {
  for (const auto& s : p.spans(ray))
    if (s.name == name && !s.spans.empty()) return s.spans.front().entryMm;
  ADD_FAILURE() << name << " not on the ray";
  return 0;
}

}  // namespace

// Two spherical shells along the ray: the front one nearly transparent, the back one
// opaque. The picture shows the back shell through both walls of the front one.
TEST(PaperCases, BackShellWinsThroughTwoTransparentWallsWhileFirstHitTakesTheFront) {
  phantom::Phantom p;
  p.add(phantom::SphericalShell{{0, 0, -18}, 10, 12}, 300, "front");
  p.add(phantom::SphericalShell{{0, 0, 18}, 10, 13}, 1000, "back");
  const auto voxels = picking_test::voxelize(p, cubeGrid(80, 1.0));
  TransferFunction tf;
  tf.scalarOpacity.points = {{0, 0}, {100, 0}, {200, 0.04}, {400, 0.04}, {600, 0.9}, {1100, 0.9}};
  const Picker picker(sceneOf(voxels, tf));
  const Ray ray{{0, 0, -60}, {0, 0, 1}};

  PickOptions o;
  o.position = Position::Front;
  const PickResult w = picker.pick(ray, o);
  ASSERT_TRUE(w.hit);
  EXPECT_NEAR(w.s, entryOf(p, "back", ray), kSurfaceTolMm);
  EXPECT_GT(w.jump, 0.5);
  EXPECT_LT(w.runnerUpJump, 0.2);  // one transparent wall
  EXPECT_GT(w.confidence, 0.7);

  o.method = Method::FirstHit;
  const PickResult f = picker.pick(ray, o);
  ASSERT_TRUE(f.hit);
  EXPECT_NEAR(f.s, entryOf(p, "front", ray), kSurfaceTolMm + 0.5);  // first partial-volume voxel
}

// A foggy TF (a little opacity everywhere): first hit lands on the volume's bounding box,
// WYSIWYP on the sphere inside.
TEST(PaperCases, FoggyTfFirstHitLandsOnTheBoundingBoxWysiwypOnTheSphere) {
  phantom::Phantom p;
  p.add(phantom::Sphere{{0, 0, 0}, 10}, 1000, "sphere");
  const auto voxels = picking_test::voxelize(p, cubeGrid(64, 1.0));
  TransferFunction tf;
  tf.scalarOpacity.points = {{0, 0.003}, {400, 0.003}, {600, 0.8}, {1000, 0.8}};
  const Picker picker(sceneOf(voxels, tf));
  const Ray ray{{3, -2, -80}, {0, 0, 1}};

  PickOptions o;
  o.method = Method::FirstHit;
  const PickResult f = picker.pick(ray, o);
  ASSERT_TRUE(f.hit);
  // The box face (voxel centres span +-31.5 mm), within one 0.5 mm step.
  EXPECT_NEAR(f.positionLps.z, -31.5, 0.5 + 1e-9);
  EXPECT_LE(f.s - f.sEnter, 0.5 + 1e-9);

  o.method = Method::Wysiwyp;
  o.position = Position::Front;
  const PickResult w = picker.pick(ray, o);
  ASSERT_TRUE(w.hit);
  EXPECT_NEAR(w.s, entryOf(p, "sphere", ray), kSurfaceTolMm);
}

// A faint vessel: clearly visible, but its accumulated opacity never reaches 0.5.
TEST(PaperCases, FaintVesselIsMissedByTheThresholdButPickedByWysiwyp) {
  phantom::Phantom p;
  p.add(phantom::Cylinder{{-30, 0, 0}, {30, 0, 0}, 1.5}, 300, "vessel");
  const auto voxels = picking_test::voxelize(p, cubeGrid(64, 1.0));
  TransferFunction tf;
  tf.scalarOpacity.points = {{0, 0}, {100, 0}, {200, 0.15}, {3000, 0.15}};
  const Picker picker(sceneOf(voxels, tf));
  const Ray ray{{5, 0.2, -50}, {0, 0, 1}};

  PickOptions o;
  o.method = Method::Threshold;
  const PickResult t = picker.pick(ray, o);
  EXPECT_FALSE(t.hit);
  EXPECT_EQ(t.reason, MissReason::ThresholdNotReached);
  EXPECT_GT(t.finalOpacity, 0.2);
  EXPECT_LT(t.finalOpacity, 0.5);

  o.method = Method::Wysiwyp;
  const PickResult w = picker.pick(ray, o);
  ASSERT_TRUE(w.hit);
  EXPECT_NEAR(w.centreLps.z, 0.0, 0.5);  // the vessel's axis
  EXPECT_NEAR(w.sFront, entryOf(p, "vessel", ray), kSurfaceTolMm);
}
