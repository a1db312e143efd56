// The truth engine against closed-form compositing and hand-built phantoms.
#include <gtest/gtest.h>

#include <cmath>

#include "accuracy/case_builder.h"
#include "accuracy/truth.h"

using namespace accuracy;

TEST(Truth, SingleSlabContributesItsClosedFormOpacity) {
  const auto tf = opacityTf("t", {{0, 0}, {100, 0.2}});
  const auto truth = dominantStructure({{10, 15, 100, "slab"}}, tf);
  ASSERT_TRUE(truth);
  EXPECT_NEAR(truth->contribution, 1 - std::pow(0.8, 5), 1e-12);
  EXPECT_DOUBLE_EQ(truth->sFrontMm, 10);
  EXPECT_DOUBLE_EQ(truth->sBackMm, 15);
}

TEST(Truth, FaintFrontLosesToAnOpaqueBackAndConsecutivePiecesOfOneStructureAddUp) {
  const auto tf = opacityTf("t", {{0, 0}, {100, 0.1}, {200, 0.9}});
  // The back structure comes in two pieces of different value: they form one structure.
  const auto truth =
      dominantStructure({{0, 2, 100, "front"}, {2, 10, 0, "background"}, {10, 11, 200, "back"}, {11, 12, 100, "back"}},
                        tf);
  ASSERT_TRUE(truth);
  EXPECT_EQ(truth->structure, "back");
  EXPECT_DOUBLE_EQ(truth->sFrontMm, 10);
  EXPECT_DOUBLE_EQ(truth->sBackMm, 12);
  const double front = 1 - 0.81;
  EXPECT_NEAR(truth->runnerUpContribution, front, 1e-12);
  EXPECT_NEAR(truth->contribution, (1 - front) * (1 - 0.1 * 0.9), 1e-12);
}

TEST(Truth, NothingVisibleHasNoTruthAndEqualContributionsPickTheFrontMost) {
  const auto tf = opacityTf("t", {{0, 0}, {100, 1}});
  EXPECT_FALSE(dominantStructure({{0, 5, 0, "air"}}, tf));
  // A fully opaque first structure takes everything; the second gets nothing.
  const auto truth = dominantStructure({{0, 1, 100, "a"}, {1, 2, 0, "gap"}, {2, 3, 100, "b"}}, tf);
  ASSERT_TRUE(truth);
  EXPECT_EQ(truth->structure, "a");
  EXPECT_DOUBLE_EQ(truth->runnerUpContribution, 0);
}

TEST(Truth, VolumeSpanIsTheBoxOfVoxelCentresAlsoForObliqueGrids) {
  const core::Grid g = centredGrid({11, 21, 5}, {1, 0.5, 2});
  const auto empty = voxelizePhantom({}, g);
  const picking::VolumeView view = viewOf(*empty.voxels);
  const auto span = volumeSpan(view, {{0, 0, -50}, {0, 0, 1}});
  ASSERT_TRUE(span);
  EXPECT_NEAR(span->enterMm, 50 - 4, 1e-9);  // z voxel centres at -4..4 mm
  EXPECT_NEAR(span->exitMm, 50 + 4, 1e-9);
  EXPECT_FALSE(volumeSpan(view, {{6, 0, -50}, {0, 0, 1}}));  // x centres end at 5 mm

  // Rotated 90 degrees about z: the grid's i axis runs along LPS y, so x now spans +-5 mm in y.
  const core::Grid r = centredGrid({11, 21, 5}, {1, 0.5, 2}, rotation({0, 0, 1}, 90));
  const auto rotated = voxelizePhantom({}, r);
  const auto along = volumeSpan(viewOf(*rotated.voxels), {{0, -50, 0}, {0, 1, 0}});
  ASSERT_TRUE(along);
  EXPECT_NEAR(along->exitMm - along->enterMm, 10, 1e-9);
}

TEST(Truth, PhantomSegmentsFollowTheShapesAndTheirPaintingOrder) {
  phantom::Phantom p;
  p.add(phantom::Sphere{{0, 0, 0}, 10}, 100, "outer");
  p.add(phantom::Sphere{{0, 0, 0}, 4}, 200, "inner");
  const picking::Ray ray{{0, 0, -20}, {0, 0, 1}};
  const auto segs = phantomSegments(p, ray, {0, 40});
  ASSERT_EQ(segs.size(), 5u);
  EXPECT_EQ(segs[0].structure, "background");
  EXPECT_EQ(segs[1].structure, "outer");
  EXPECT_NEAR(segs[1].startMm, 10, 1e-9);
  EXPECT_EQ(segs[2].structure, "inner");
  EXPECT_NEAR(segs[2].startMm, 16, 1e-9);
  EXPECT_NEAR(segs[2].endMm, 24, 1e-9);
  EXPECT_EQ(segs[3].structure, "outer");
  EXPECT_EQ(segs[4].structure, "background");
}

TEST(Truth, SampledFieldRunsMatchAVoxelizedSlab) {
  phantom::Phantom p;
  p.add(phantom::Box{{-20, -20, -3}, {20, 20, 3}}, 100, "slab");
  const auto v = voxelizePhantom(p, centredGrid({9, 9, 21}, {1, 1, 1}));
  const picking::VolumeView view = viewOf(*v.voxels);
  const picking::Ray ray{{0, 0, -30}, {0, 0, 1}};
  const auto tf = opacityTf("t", {{0, 0}, {50, 0}, {100, 0.5}});
  const auto span = volumeSpan(view, ray);
  ASSERT_TRUE(span);
  const auto truth = dominantStructure(sampledFieldSegments(view, ray, *span, 0.01, tf), tf);
  ASSERT_TRUE(truth);
  EXPECT_EQ(truth->structure, "run 1");
  // Values rise from 0 to 100 across one voxel at the faces z = +-3; opacity starts at 50.
  EXPECT_NEAR(truth->sFrontMm, 30 - 3, 0.6);
  EXPECT_NEAR(truth->sBackMm, 30 + 3, 0.6);
}

TEST(Truth, ToleranceIsAQuarterOfTheThicknessButAtLeastOneVoxel) {
  picking::VolumeView v;
  v.grid.spacingMm = {0.5, 0.5, 3};
  Truth thin{"t", 10, 11, 1, 0};
  Truth thick{"t", 10, 30, 1, 0};
  EXPECT_DOUBLE_EQ(toleranceMm(thin, v), 3);
  EXPECT_DOUBLE_EQ(toleranceMm(thick, v), 5);
}
