// core::Grid against hand-computed index <-> LPS values on an oblique grid (45 degrees about
// the S axis) and a sheared one (gantry tilt: the k axis leans 36.87 degrees towards P).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/grid.h"
#include "core/voxel_type.h"

namespace {

using core::Vec3;

void expectNear(const Vec3& actual, const Vec3& expected, double tolerance = 1e-12) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// i along (1,1,0)/sqrt2, j along (-1,1,0)/sqrt2, k along S; spacing sqrt2, sqrt2, 2 mm, so one
// index step is (1,1,0), (-1,1,0) and (0,0,2) mm.
core::Grid obliqueGrid() {
  const double s = std::sqrt(0.5);
  core::Grid g;
  g.dims = {3, 5, 2};
  g.spacingMm = {std::sqrt(2.0), std::sqrt(2.0), 2};
  g.originLps = {1, 2, 3};
  g.direction = {s, -s, 0, s, s, 0, 0, 0, 1};
  return g;
}

// Axial slices 5 mm apart along a k axis tilted in the j-k plane: k column (0, 0.6, 0.8).
core::Grid tiltedGrid() {
  core::Grid g;
  g.dims = {4, 4, 6};
  g.spacingMm = {1, 1, 5};
  g.direction = {1, 0, 0, 0, 1, 0.6, 0, 0, 0.8};
  return g;
}

TEST(CoreGrid, ObliqueIndexToLpsMatchesHandComputedPoints) {
  const core::Grid g = obliqueGrid();
  expectNear(g.indexToLps(0, 0, 0), {1, 2, 3});
  // (1,2,3) + 1*(1,1,0) + 2*(-1,1,0) + 3*(0,0,2)
  expectNear(g.indexToLps({1, 2, 3}), {0, 5, 9});
  expectNear(g.indexToLps(0.5, 0, 0), {1.5, 2.5, 3});
}

TEST(CoreGrid, ObliqueLpsToIndexInvertsIt) {
  const core::Grid g = obliqueGrid();
  expectNear(g.lpsToIndex({0, 5, 9}), {1, 2, 3});
  expectNear(g.lpsToIndex({1, 2, 3}), {0, 0, 0});
  for (const Vec3& ijk : {Vec3{0.25, -1.5, 7}, Vec3{2, 4, 1}, Vec3{-3, 0.1, 0.9}})
    expectNear(g.lpsToIndex(g.indexToLps(ijk)), ijk, 1e-12);
}

TEST(CoreGrid, ShearedIndexToLpsFollowsTheTiltedAxis) {
  const core::Grid g = tiltedGrid();
  // k = 4 is 20 mm along (0, 0.6, 0.8): 12 mm posterior, 16 mm superior.
  expectNear(g.indexToLps(2, 3, 4), {2, 15, 16});
  expectNear(g.lpsToIndex({2, 15, 16}), {2, 3, 4});
  // (0,3,4) = 1 slice (0,3,4) + 0 rows: the in-plane offset of a tilted stack is shear, not j.
  expectNear(g.lpsToIndex({0, 3, 4}), {0, 0, 1});
}

// The MPR panes' case: 18.5 degrees of tilt, anisotropic voxels, off-grid index.
TEST(CoreGrid, ShearedRoundTripAtAContinuousIndex) {
  const double t = 18.5 * M_PI / 180;
  core::Grid g;
  g.dims = {10, 12, 14};
  g.spacingMm = {0.5, 0.6, 2.5};
  g.originLps = {-3, 4, -20};
  g.direction = {1, 0, 0, 0, 1, std::sin(t), 0, 0, std::cos(t)};
  const Vec3 ijk{3.25, 7.5, 11};
  const Vec3 lps = g.indexToLps(ijk);
  expectNear(lps, {-3 + 0.5 * 3.25, 4 + 0.6 * 7.5 + 2.5 * 11 * std::sin(t), -20 + 2.5 * 11 * std::cos(t)});
  expectNear(g.lpsToIndex(lps), ijk, 1e-9);
}

TEST(CoreGrid, SingularDirectionHasNoIndex) {
  core::Grid g;
  g.dims = {2, 2, 2};
  g.direction = {1, 1, 0, 0, 0, 0, 0, 0, 1};  // i and j both along L
  const Vec3 ijk = g.lpsToIndex({1, 1, 1});
  EXPECT_TRUE(std::isnan(ijk.x) && std::isnan(ijk.y) && std::isnan(ijk.z));
}

TEST(CoreGrid, IndexToLpsMatrixIsScaledDirectionAndOrigin) {
  const core::Mat4 m = obliqueGrid().indexToLpsMatrix();
  const core::Mat4 expected{1, -1, 0, 1,  //
                            1, 1, 0, 2,   //
                            0, 0, 2, 3,   //
                            0, 0, 0, 1};
  for (size_t n = 0; n < 16; ++n) EXPECT_NEAR(m[n], expected[n], 1e-12) << "element " << n;
}

TEST(CoreGrid, ObliqueCornersBoundsAndCentre) {
  const core::Grid g = obliqueGrid();
  EXPECT_EQ(g.voxelCount(), 30);
  // Index corners (0|2, 0|4, 0|1) by hand: x = 1 + i - j, y = 2 + i + j, z = 3 + 2k.
  const Vec3 expected[8] = {{1, 2, 3}, {3, 4, 3},  {-3, 6, 3}, {-1, 8, 3},
                            {1, 2, 5}, {3, 4, 5}, {-3, 6, 5}, {-1, 8, 5}};
  const auto corners = g.cornersLps();
  for (size_t c = 0; c < 8; ++c) expectNear(corners[c], expected[c]);

  const std::array<double, 6> b = g.boundsLps();
  for (int a = 0; a < 3; ++a) {
    double lo = 1e300, hi = -1e300;
    for (const Vec3& p : expected) lo = std::min(lo, p[a]), hi = std::max(hi, p[a]);
    EXPECT_DOUBLE_EQ(b[size_t(2 * a)], lo) << "axis " << a;
    EXPECT_DOUBLE_EQ(b[size_t(2 * a + 1)], hi) << "axis " << a;
  }
  // The centre of a parallelepiped is the mean of its corners.
  Vec3 mean;
  for (const Vec3& p : expected) mean = mean + 0.125 * p;
  expectNear(g.centreLps(), mean);
  expectNear(g.centreLps(), {0, 5, 4});
}

TEST(CoreVoxelType, SizesAndNames) {
  EXPECT_EQ(core::voxelSize(core::VoxelType::Int16), 2u);
  EXPECT_EQ(core::voxelSize(core::VoxelType::Float32), 4u);
  EXPECT_STREQ(core::voxelTypeName(core::VoxelType::Int16), "int16");
  EXPECT_STREQ(core::voxelTypeName(core::VoxelType::Float32), "float32");
}

}  // namespace
