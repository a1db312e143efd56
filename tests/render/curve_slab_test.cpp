// What an MPR pane shows of a curve and edits on it (render/curve_overlay): the part of a
// segment within a slab about the slice plane, against the plane distances worked out by hand
// (an axis-aligned slab, an oblique one, segments parallel to it, inside and out), and the
// curve's pieces in the slab projected onto the plane.
#include <gtest/gtest.h>

#include <cmath>

#include "render/curve_overlay.h"

namespace {

using core::Vec3;

TEST(CurveSlab, ASegmentAcrossTheSlabIsClippedAtItsFaces) {
  double t0 = -1, t1 = -1;
  // From z = -10 to z = 10 through the slab |z| <= 2: the middle fifth.
  ASSERT_TRUE(render::segmentInSlab({0, 0, -10}, {0, 0, 10}, {5, 5, 0}, {0, 0, 1}, 2.0, &t0, &t1));
  EXPECT_NEAR(t0, 0.4, 1e-15);
  EXPECT_NEAR(t1, 0.6, 1e-15);
  // The other way along it: the same part, t0 <= t1 still.
  ASSERT_TRUE(render::segmentInSlab({0, 0, 10}, {0, 0, -10}, {0, 0, 0}, {0, 0, 1}, 2.0, &t0, &t1));
  EXPECT_NEAR(t0, 0.4, 1e-15);
  EXPECT_NEAR(t1, 0.6, 1e-15);
  // Starting inside: from its start to the face.
  ASSERT_TRUE(render::segmentInSlab({0, 0, 1}, {0, 0, 7}, {0, 0, 0}, {0, 0, 1}, 2.0, &t0, &t1));
  EXPECT_EQ(t0, 0);
  EXPECT_NEAR(t1, 1.0 / 6, 1e-15);
  // Wholly on one side, or parallel outside: nothing; parallel inside: all of it.
  EXPECT_FALSE(render::segmentInSlab({0, 0, 3}, {0, 0, 10}, {0, 0, 0}, {0, 0, 1}, 2.0, &t0, &t1));
  EXPECT_FALSE(render::segmentInSlab({-4, 0, 2.5}, {4, 1, 2.5}, {0, 0, 0}, {0, 0, 1}, 2.0, &t0, &t1));
  ASSERT_TRUE(render::segmentInSlab({-4, 0, -1.5}, {4, 1, -1.5}, {0, 0, 0}, {0, 0, 1}, 2.0, &t0, &t1));
  EXPECT_EQ(t0, 0);
  EXPECT_EQ(t1, 1);
}

TEST(CurveSlab, OnAnObliquePlaneTheClippedEndsLieOnTheFaces) {
  const Vec3 n = core::normalized({1, 2, -2}), origin{3, -1, 4};
  const Vec3 a = origin - 9.0 * n + Vec3{2, -2, -1}, b = origin + 6.0 * n + Vec3{-1, 3, 2};
  const double h = 2.5;
  double t0 = -1, t1 = -1;
  ASSERT_TRUE(render::segmentInSlab(a, b, origin, n, h, &t0, &t1));
  // {2,-2,-1} and {-1,3,2} are across n ({2,-2,-1}.n = 0, {-1,3,2}.n = 1/3): signed distances
  // -9 at a and 6 + 1/3 at b, so the faces -h and +h are crossed at these parameters.
  const double da = -9, db = 6 + 1.0 / 3;
  EXPECT_NEAR(t0, (-h - da) / (db - da), 1e-12);
  EXPECT_NEAR(t1, (h - da) / (db - da), 1e-12);
  EXPECT_NEAR(dot(a + t0 * (b - a) - origin, n), -h, 1e-12);
  EXPECT_NEAR(dot(a + t1 * (b - a) - origin, n), h, 1e-12);
}

TEST(CurveSlab, TheCurveNearThePlaneIsItsPiecesInTheSlabProjectedOntoIt) {
  // In and out of the slab |z| <= 1 twice: two pieces, each flat on z = 0.
  const picking::Polyline curve{{0, 0, -4}, {4, 0, 0}, {8, 0, 4}, {12, 0, 0.5}, {16, 0, -0.5}};
  const std::vector<picking::Polyline> pieces = render::curveNearPlane(curve, {0, 0, 0}, {0, 0, 1}, 1.0);
  ASSERT_EQ(pieces.size(), 2u);
  for (const picking::Polyline& piece : pieces)
    for (const Vec3& p : piece) EXPECT_EQ(p.z, 0);
  // The first: x from 3 to 5 (where z = -1 and 1) through the vertex at x = 4.
  ASSERT_EQ(pieces[0].size(), 3u);
  EXPECT_NEAR(pieces[0].front().x, 3, 1e-12);
  EXPECT_NEAR(pieces[0][1].x, 4, 1e-12);
  EXPECT_NEAR(pieces[0].back().x, 5, 1e-12);
  // The second enters at z = 1 (x = 11 3/7) and stays in to the curve's end.
  ASSERT_EQ(pieces[1].size(), 3u);
  EXPECT_NEAR(pieces[1].front().x, 8 + 4 * 3.0 / 3.5, 1e-12);
  EXPECT_NEAR(pieces[1].back().x, 16, 1e-12);
}

}  // namespace
