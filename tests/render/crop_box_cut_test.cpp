// The crop box's cut by a pane's plane and its faces moved (render/crop_box_cut). Truths: the
// box's corners in index space (an axis-aligned cut is the rectangle of the box's lo/hi
// indices on the two in-plane axes), every edge's ends lying on the face it is labelled with
// (for random oblique planes on an oblique, anisotropic grid), and the clamping rules.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "render/crop_box_cut.h"

namespace {

using core::Vec3;

core::Grid obliqueGrid() {
  core::Grid g;
  g.dims = {41, 31, 21};
  g.spacingMm = {0.8, 1.5, 2.5};
  const double c = std::cos(0.3), s = std::sin(0.3);
  g.direction = {c, -s, 0, s, c, 0, 0, 0, 1};  // rotated 0.3 rad about z
  g.originLps = {-20, 5, 11};
  return g;
}

double component(const Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

const std::array<double, 6> kBox{3.5, 30.25, 2, 27.5, 4.75, 16};

TEST(CropBoxCut, ThePlaneAcrossTwoAxesCutsTheBoxsRectangle) {
  const core::Grid g = obliqueGrid();
  // The plane of the i and j axes through k = 9.
  const Vec3 point = g.indexToLps(10, 10, 9);
  const Vec3 normal = core::normalized(cross(g.indexToLps(1, 0, 0) - g.indexToLps(0, 0, 0),
                                              g.indexToLps(0, 1, 0) - g.indexToLps(0, 0, 0)));
  const render::CropBoxCut cut = render::cropBoxCut(g, kBox, point, normal);
  ASSERT_EQ(cut.cornersLps.size(), 4u);
  ASSERT_EQ(cut.edgeFace.size(), 4u);
  std::set<std::pair<double, double>> corners;
  for (const Vec3& p : cut.cornersLps) {
    const Vec3 ijk = g.lpsToIndex(p);
    EXPECT_NEAR(ijk.z, 9.0, 1e-9);
    const double i = std::abs(ijk.x - kBox[0]) < 1e-9 ? kBox[0] : kBox[1];
    const double j = std::abs(ijk.y - kBox[2]) < 1e-9 ? kBox[2] : kBox[3];
    EXPECT_NEAR(ijk.x, i, 1e-9);
    EXPECT_NEAR(ijk.y, j, 1e-9);
    corners.insert({i, j});
  }
  EXPECT_EQ(corners.size(), 4u) << "the four corners of the box's i-j rectangle";
  // The four edges lie on the four side faces, each once.
  EXPECT_EQ(std::set<int>(cut.edgeFace.begin(), cut.edgeFace.end()), (std::set<int>{0, 1, 2, 3}));
}

TEST(CropBoxCut, EveryEdgeLiesOnItsFaceForObliquePlanes) {
  const core::Grid g = obliqueGrid();
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vec3 centre = g.indexToLps(0.5 * (kBox[0] + kBox[1]), 0.5 * (kBox[2] + kBox[3]), 0.5 * (kBox[4] + kBox[5]));
  int cuts = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 normal{u(rng), u(rng), u(rng)};
    if (norm(normal) < 0.1) continue;
    const Vec3 point = centre + 12.0 * Vec3{u(rng), u(rng), u(rng)};
    const render::CropBoxCut cut = render::cropBoxCut(g, kBox, point, normal);
    if (cut.cornersLps.empty()) continue;
    ++cuts;
    const size_t n = cut.cornersLps.size();
    ASSERT_GE(n, 3u);
    ASSERT_LE(n, 6u);
    ASSERT_EQ(cut.edgeFace.size(), n);
    for (size_t k = 0; k < n; ++k) {
      EXPECT_NEAR(dot(cut.cornersLps[k] - point, core::normalized(normal)), 0.0, 1e-9);
      const int face = cut.edgeFace[k];
      for (const Vec3& end : {cut.cornersLps[k], cut.cornersLps[(k + 1) % n]})
        EXPECT_NEAR(component(g.lpsToIndex(end), face / 2), kBox[size_t(face)], 1e-7) << "trial " << trial;
    }
  }
  EXPECT_GT(cuts, 100);
}

TEST(CropBoxCut, MovedFacesGoToThePointAndStayInsideTheVolume) {
  const core::Grid g = obliqueGrid();
  // One face to the point's index along its axis; the other entries untouched.
  std::array<double, 6> moved = render::movedFaces(g, kBox, {5}, g.indexToLps(7, 3, 12.25));
  EXPECT_NEAR(moved[5], 12.25, 1e-9);
  for (int f = 0; f < 5; ++f) EXPECT_EQ(moved[size_t(f)], kBox[size_t(f)]);
  // A corner: two faces at once.
  moved = render::movedFaces(g, kBox, {0, 3}, g.indexToLps(6.5, 20, 9));
  EXPECT_NEAR(moved[0], 6.5, 1e-9);
  EXPECT_NEAR(moved[3], 20.0, 1e-9);
  // Never past the opposite face, never outside the voxel centres.
  moved = render::movedFaces(g, kBox, {1}, g.indexToLps(1, 0, 0));
  EXPECT_EQ(moved[1], kBox[0]);
  moved = render::movedFaces(g, kBox, {1, 4}, g.indexToLps(99, 0, -5));
  EXPECT_EQ(moved[1], 40.0);
  EXPECT_EQ(moved[4], 0.0);
}

}  // namespace
