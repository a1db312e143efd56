// What a view draws of a ruler or an angle (render/measure_geometry): against hand-computed
// geometry on an oblique plane — in-plane measurements projected whole, crossings where the
// segment meets the plane (the point's distance to the plane 0, on the segment), nothing for
// measurements away from the slice, labels where a reader looks, the grabbed point where the view shows it.
#include <gtest/gtest.h>

#include <cmath>

#include "render/measure_geometry.h"

namespace {

using core::Vec3;

double planeDistance(const Vec3& p, const Vec3& origin, const Vec3& normal) {
  return dot(p - origin, core::normalized(normal));
}

TEST(MeasureGeometry, TheWholeMeasurementIn3D) {
  const render::MeasureGeometry ruler = render::wholeMeasure({{0, 0, 0}, {10, 0, 4}}, "L-1  10.8 mm");
  ASSERT_EQ(ruler.segments.size(), 1u);
  EXPECT_EQ(ruler.points.size(), 2u);
  ASSERT_TRUE(ruler.labelAt);
  EXPECT_DOUBLE_EQ(ruler.labelAt->x, 5);
  EXPECT_DOUBLE_EQ(ruler.labelAt->z, 2);
  const render::MeasureGeometry angle = render::wholeMeasure({{1, 0, 0}, {0, 0, 0}, {0, 1, 0}}, "A-1");
  EXPECT_EQ(angle.segments.size(), 2u);
  EXPECT_EQ(angle.labelAt->x, 0);  // at the vertex
  const render::MeasureGeometry placing = render::wholeMeasure({{3, 4, 5}}, "");
  EXPECT_TRUE(placing.segments.empty());
  EXPECT_EQ(placing.points.size(), 1u);
}

TEST(MeasureGeometry, ASliceShowsWhatLiesOnItOrCrossesIt) {
  // An oblique plane through (1, 2, 3).
  const Vec3 origin{1, 2, 3}, normal = core::normalized(Vec3{1, 2, 2});
  // Two points 0.3 mm either side of the plane, 20 mm apart in it.
  const Vec3 inPlane = core::normalized(core::cross(normal, {0, 0, 1}));
  const Vec3 a = origin + 0.3 * normal, b = origin + 20.0 * inPlane - 0.3 * normal;
  const render::MeasureGeometry near = render::measureOnPlane({a, b}, "L", origin, normal, 0.5);
  ASSERT_EQ(near.segments.size(), 1u);
  for (const Vec3& p : near.segments[0]) EXPECT_NEAR(planeDistance(p, origin, normal), 0, 1e-12);
  EXPECT_NEAR(norm(near.segments[0][1] - near.segments[0][0]), 20.0, 1e-12);  // projected: the in-plane length
  EXPECT_EQ(near.points.size(), 2u);
  ASSERT_TRUE(near.labelAt);
  EXPECT_NEAR(norm(*near.labelAt - (origin + 10.0 * inPlane)), 0, 1e-12);  // the middle

  // The same ruler seen by a thinner slice crosses it: one marker, exactly where the
  // segment meets the plane (here its middle, by symmetry).
  const render::MeasureGeometry crossing = render::measureOnPlane({a, b}, "L", origin, normal, 0.1);
  EXPECT_TRUE(crossing.segments.empty());
  ASSERT_EQ(crossing.points.size(), 1u);
  EXPECT_NEAR(planeDistance(crossing.points[0], origin, normal), 0, 1e-12);
  EXPECT_NEAR(norm(crossing.points[0] - 0.5 * (a + b)), 0, 1e-12);
  EXPECT_TRUE(crossing.labelAt);

  // A ruler wholly on one side, beyond the tolerance: nothing.
  const render::MeasureGeometry away = render::measureOnPlane({a + 5.0 * normal, b + 6.0 * normal}, "L", origin, normal, 0.5);
  EXPECT_TRUE(away.segments.empty());
  EXPECT_TRUE(away.points.empty());
  EXPECT_FALSE(away.labelAt);
}

TEST(MeasureGeometry, AnAngleOnASliceIsLabelledAtItsVertex) {
  // Axial plane z = 10; the vertex and one arm's end on it, the other arm running through it.
  const Vec3 origin{0, 0, 10}, normal{0, 0, 1};
  const Vec3 end1{10, 0, 10}, vertex{0, 0, 10}, end2{0, 8, 30};
  const render::MeasureGeometry g = render::measureOnPlane({end1, vertex, end2}, "A", origin, normal, 0.5);
  ASSERT_EQ(g.segments.size(), 1u);  // the arm on the slice
  ASSERT_TRUE(g.labelAt);
  EXPECT_EQ(g.labelAt->x, 0);
  EXPECT_EQ(g.labelAt->y, 0);
  EXPECT_EQ(g.points.size(), 2u);  // the vertex and the arm's end (the other arm only touches at the vertex)

  // Seen from a slice half-way up the second arm: its crossing alone.
  const render::MeasureGeometry up = render::measureOnPlane({end1, vertex, end2}, "A", {0, 0, 20}, normal, 0.5);
  EXPECT_TRUE(up.segments.empty());
  ASSERT_EQ(up.points.size(), 1u);
  EXPECT_NEAR(up.points[0].y, 4, 1e-12);
  EXPECT_NEAR(up.points[0].z, 20, 1e-12);
}

TEST(MeasureGeometry, TheGrabbedPointIsMarkedWhereTheViewShowsIt) {
  const Vec3 end1{10, 0, 10}, vertex{0, 0, 10}, end2{0, 8, 30};
  // In 3D, wherever it is; none when nothing is grabbed.
  const render::MeasureGeometry whole = render::wholeMeasure({end1, vertex, end2}, "A", 2);
  ASSERT_TRUE(whole.grabbed);
  EXPECT_EQ(norm(*whole.grabbed - end2), 0);
  EXPECT_FALSE(render::wholeMeasure({end1, vertex, end2}, "A").grabbed);
  // On a slice 0.3 mm off the vertex (within tolerance): projected onto the plane.
  const render::MeasureGeometry onSlice = render::measureOnPlane({end1, vertex, end2}, "A", {0, 0, 10.3}, {0, 0, 1}, 0.5, 1);
  ASSERT_TRUE(onSlice.grabbed);
  EXPECT_NEAR(norm(*onSlice.grabbed - Vec3{0, 0, 10.3}), 0, 1e-12);
  // The grabbed end 20 mm off the slice is not shown there, though its arm crosses it.
  const render::MeasureGeometry away = render::measureOnPlane({end1, vertex, end2}, "A", {0, 0, 20}, {0, 0, 1}, 0.5, 2);
  EXPECT_FALSE(away.grabbed);
  EXPECT_EQ(away.points.size(), 1u);
}

}  // namespace
