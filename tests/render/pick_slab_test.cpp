// The picked plane and "slab from pick" with the real picker on an analytic sphere: the
// plane goes through the pick facing the viewer; a semi-transparent sphere is visible over
// its whole chord, so the slab must span the chord (entry to exit, known analytically).
#include <gtest/gtest.h>

#include <cmath>

#include "phantom/model.h"
#include "phantom/voxelize.h"
#include "picking/pick.h"
#include "render/pick_slab.h"

namespace {

using render::Vec3;

struct SpherePick {
  phantom::Voxels voxels;
  picking::PickResult pick;
  Vec3 centre{3, -2, 4}, direction = normalized(Vec3{0.3, 0.4, 0.87});
  double radius = 15;
};

const SpherePick& spherePick() {
  static const SpherePick s = [] {
    SpherePick x;
    phantom::Phantom p;
    p.backgroundValue = 0;
    p.add(phantom::Sphere{x.centre, x.radius}, 100, "sphere");
    core::Grid g;
    g.dims = {64, 64, 64};
    g.originLps = {-31.5, -31.5, -31.5};
    phantom::VoxelizeOptions o;
    o.type = core::VoxelType::Float32;
    o.supersample = 3;
    x.voxels = phantom::voxelize(p, g, o);
    picking::Scene scene;
    scene.volume.voxels = x.voxels.floatVoxels.data();
    scene.volume.type = core::VoxelType::Float32;
    scene.volume.grid = g;
    scene.tf.scalarOpacity.points = {{40, 0.0}, {60, 0.04}};  // faint: the whole chord shows
    scene.sampleDistanceMm = 0.25;
    picking::Ray ray;
    ray.originLps = x.centre - 80.0 * x.direction;
    ray.direction = x.direction;
    x.pick = picking::pick(scene, ray);
    return x;
  }();
  return s;
}

TEST(PickedPlane, GoesThroughThePickFacingTheViewer) {
  const SpherePick& s = spherePick();
  ASSERT_TRUE(s.pick.hit);
  const Vec3 cameraUp{0, 0.9, -0.4};  // not perpendicular to the view: projected
  const render::SlicePlane plane = render::pickedPlane(s.pick, s.direction, cameraUp, 200, 100, 0.5);
  EXPECT_NEAR(norm(plane.centreLps - s.pick.positionLps), 0, 1e-9);
  EXPECT_NEAR(dot(plane.normalLps, s.direction), 1, 1e-12);
  EXPECT_GT(dot(plane.upLps, cameraUp), 0.9 * norm(cameraUp - dot(cameraUp, s.direction) * s.direction));
  picking::PickResult miss;
  EXPECT_THROW(render::pickedPlane(miss, s.direction, std::nullopt, 10, 10, 1), std::invalid_argument);
}

TEST(SlabFromPick, SpansTheVisibleChordOfASemiTransparentSphere) {
  const SpherePick& s = spherePick();
  ASSERT_TRUE(s.pick.hit);
  const render::SlicePlane plane = render::pickedPlane(s.pick, s.direction, std::nullopt, 64, 64, 1);
  const render::PlaneSlab slab = render::slabFromPick(plane, s.pick, render::SlabMode::Mip);
  // Truth: the ray runs through the centre, so the sphere spans centre -/+ radius along it.
  const double entry = slab.plane.offsetAlongNormal(s.centre - s.radius * s.direction);
  const double exit = slab.plane.offsetAlongNormal(s.centre + s.radius * s.direction);
  EXPECT_NEAR(slab.slab.thicknessMm, 2 * s.radius, 2.0);  // within two voxels of the chord
  EXPECT_NEAR(entry, -0.5 * slab.slab.thicknessMm, 1.0);
  EXPECT_NEAR(exit, 0.5 * slab.slab.thicknessMm, 1.0);
  // The plane only moved along its normal; the axes are the picked plane's.
  EXPECT_NEAR(norm(cross(slab.plane.centreLps - plane.centreLps, plane.normalLps)), 0, 1e-9);
  EXPECT_EQ(slab.plane.rightLps.x, plane.rightLps.x);
  EXPECT_EQ(slab.slab.mode, render::SlabMode::Mip);
}

}  // namespace
