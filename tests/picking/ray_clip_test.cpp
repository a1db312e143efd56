// Ray clipping against the oriented volume box, the cropping box and clip planes. The
// phantom model's OrientedBox intersection is an independent implementation of the box.
#include <gtest/gtest.h>

#include <random>

#include "picking/ray_clip.h"
#include "phantom/shapes.h"
#include "tests/picking/picking_fixture.h"

using namespace picking;

namespace {

const std::vector<int16_t> kVoxels(40 * 30 * 20, 0);

Scene boxScene(Mat3 direction, Vec3 spacing, Vec3 origin) {
  Scene s;
  s.volume.voxels = kVoxels.data();
  s.volume.grid.dims = {40, 30, 20};
  s.volume.grid.spacingMm = spacing;
  s.volume.grid.originLps = origin;
  s.volume.grid.direction = direction;
  return s;
}

phantom::OrientedBox boxOf(const Scene& s) {
  const VolumeView& v = s.volume;
  const Vec3 halfIdx{0.5 * (v.grid.dims[0] - 1.0), 0.5 * (v.grid.dims[1] - 1.0), 0.5 * (v.grid.dims[2] - 1.0)};
  phantom::OrientedBox b;
  b.frame.centreLps = v.grid.centreLps();
  b.frame.axes = v.grid.direction;
  b.halfExtentsMm = {halfIdx.x * v.grid.spacingMm.x, halfIdx.y * v.grid.spacingMm.y, halfIdx.z * v.grid.spacingMm.z};
  return b;
}

std::optional<RaySegment> clip(const Scene& s, const Ray& r) { return clipRay(s, indexFrame(s.volume), r); }

}  // namespace

TEST(RayClip, ObliqueAnisotropicBoxMatchesAnalyticIntersection) {
  const Scene s = boxScene(picking_test::rotation({1, 2, 3}, 37), {0.3, 0.7, 5.0}, {-5, 3, -40});
  const phantom::OrientedBox box = boxOf(s);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-60, 60);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Ray ray{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
    const auto truth = phantom::intersect(box, ray);
    const auto seg = clip(s, ray);
    ASSERT_EQ(seg.has_value(), !truth.empty()) << i;
    if (!seg) continue;
    ++hits;
    EXPECT_NEAR(seg->sEnter, truth.front().entryMm, 1e-9);
    EXPECT_NEAR(seg->sExit, truth.front().exitMm, 1e-9);
  }
  EXPECT_GT(hits, 100);
}

TEST(RayClip, CameraInsideStartsAtTheOrigin) {
  const Scene s = boxScene(kIdentity3, {1, 1, 1}, {0, 0, 0});
  const auto seg = clip(s, {{10, 10, 10}, {0, 0, -2}});
  ASSERT_TRUE(seg);
  EXPECT_EQ(seg->sEnter, 0.0);
  EXPECT_NEAR(seg->sExit, 10.0, 1e-12);
  EXPECT_FALSE(clip(s, {{10, 10, -1}, {0, 0, -1}}));  // pointing away
}

TEST(RayClip, ParallelToAFaceOnItHitsJustOutsideMisses) {
  const Scene s = boxScene(kIdentity3, {1, 1, 1}, {0, 0, 0});
  const auto on = clip(s, {{-5, 0, 7}, {1, 0, 0}});  // in the y = 0 face
  ASSERT_TRUE(on);
  EXPECT_NEAR(on->sEnter, 5.0, 1e-12);
  EXPECT_NEAR(on->sExit, 44.0, 1e-12);
  EXPECT_FALSE(clip(s, {{-5, -1e-9, 7}, {1, 0, 0}}));
}

TEST(RayClip, GrazingAnEdgeGivesAPointSegment) {
  const Scene s = boxScene(kIdentity3, {1, 1, 1}, {0, 0, 0});
  // Through the edge x = 39, y = 0 diagonally in the xy plane.
  const auto seg = clip(s, {{29, -10, 5}, {1, 1, 0}});
  ASSERT_TRUE(seg);
  EXPECT_NEAR(seg->sExit - seg->sEnter, 0.0, 1e-9);
}

TEST(RayClip, CroppingBoxAndClipPlanesNarrowTheSegment) {
  Scene s = boxScene(kIdentity3, {2, 2, 2}, {0, 0, 0});
  s.croppingIndex = std::array<double, 6>{5, 30, 0, 29, 0, 19};
  const Ray ray{{-10, 20, 20}, {1, 0, 0}};
  auto seg = clip(s, ray);
  ASSERT_TRUE(seg);
  EXPECT_NEAR(seg->sEnter, 20.0, 1e-12);  // x = 10 mm
  EXPECT_NEAR(seg->sExit, 70.0, 1e-12);   // x = 60 mm
  s.clipPlanes.push_back({{40, 0, 0}, {-1, 0, 0}});  // keeps x <= 40
  seg = clip(s, ray);
  ASSERT_TRUE(seg);
  EXPECT_NEAR(seg->sExit, 50.0, 1e-12);
  s.clipPlanes.push_back({{0, 30, 0}, {0, 1, 0}});  // keeps y >= 30: the ray (y = 20) is gone
  EXPECT_FALSE(clip(s, ray));
}

TEST(RayClip, DegenerateInputMisses) {
  const Scene s = boxScene(kIdentity3, {1, 1, 1}, {0, 0, 0});
  EXPECT_FALSE(clip(s, {{0, 0, 0}, {0, 0, 0}}));
  EXPECT_FALSE(clip(s, {{NAN, 0, 0}, {1, 0, 0}}));
  EXPECT_FALSE(clip(s, {{0, 0, 0}, {INFINITY, 0, 0}}));
}
