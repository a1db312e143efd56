// A plane's cut with a volume's box (render/plane_outline): every vertex lies on the plane
// and on the box's surface, the polygon is convex and ordered, and its area equals the
// analytic cross-section for planes whose cut is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render/plane_outline.h"

namespace {

using core::Vec3;

core::Grid box(const core::Mat3& direction) {
  core::Grid g;
  g.dims = {41, 31, 21};
  g.spacingMm = {1.0, 2.0, 3.0};  // 40 x 60 x 60 mm between voxel centres
  g.direction = direction;
  g.originLps = {-7, 4, 12};
  return g;
}

// Area of a planar polygon (vertices in order), by the cross-product sum.
double area(const std::vector<Vec3>& polygon) {
  Vec3 sum{0, 0, 0};
  for (size_t i = 0; i < polygon.size(); ++i) sum = sum + cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * norm(sum);
}

TEST(PlaneOutline, AxisAlignedCutIsTheBoxCrossSection) {
  const core::Grid g = box(core::kIdentity3);
  const Vec3 centre = g.centreLps();
  const auto axial = render::planeBoxOutline(g, centre, {0, 0, 1});
  ASSERT_EQ(axial.size(), 4u);
  EXPECT_NEAR(area(axial), 40.0 * 60.0, 1e-9);
  for (const Vec3& p : axial) EXPECT_NEAR(p.z, centre.z, 1e-9);
  // A plane at 45 degrees about x through the centre cuts the 60 x 60 mm y-z square along its
  // diagonal: a 40 x 60*sqrt(2) rectangle.
  const auto tilted = render::planeBoxOutline(g, centre, {0, 1, 1});
  ASSERT_EQ(tilted.size(), 4u);
  EXPECT_NEAR(area(tilted), 40.0 * 60.0 * std::sqrt(2.0), 1e-9);
}

TEST(PlaneOutline, RandomPlanesOnAnObliqueBox) {
  const double c = std::cos(0.4), s = std::sin(0.4);
  const core::Grid g = box({c, -s, 0, s, c, 0, 0, 0, 1});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int hexagons = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Vec3 n = normalized(Vec3{u(rng), u(rng), u(rng)});
    const Vec3 point = g.centreLps() + Vec3{10 * u(rng), 10 * u(rng), 10 * u(rng)};
    const auto polygon = render::planeBoxOutline(g, point, n);
    ASSERT_GE(polygon.size(), 3u);
    ASSERT_LE(polygon.size(), 6u);
    hexagons += polygon.size() == 6;
    for (size_t i = 0; i < polygon.size(); ++i) {
      const Vec3& p = polygon[i];
      EXPECT_NEAR(dot(p - point, n), 0, 1e-9) << "on the plane";
      // On the box's surface: inside in index space, and on at least one face.
      const Vec3 ijk = g.lpsToIndex(p);
      bool onFace = false;
      for (int a = 0; a < 3; ++a) {
        EXPECT_GT(ijk[a], -1e-9);
        EXPECT_LT(ijk[a], g.dims[size_t(a)] - 1 + 1e-9);
        onFace = onFace || std::abs(ijk[a]) < 1e-9 || std::abs(ijk[a] - (g.dims[size_t(a)] - 1)) < 1e-9;
      }
      EXPECT_TRUE(onFace);
      // Convex and ordered: every turn goes the same way about the normal.
      const Vec3& q = polygon[(i + 1) % polygon.size()];
      const Vec3& r = polygon[(i + 2) % polygon.size()];
      EXPECT_GT(dot(cross(q - p, r - q), n) * dot(cross(polygon[1] - polygon[0], polygon[2] - polygon[1]), n), 0);
    }
  }
  EXPECT_GT(hexagons, 0);
}

TEST(PlaneOutline, APlaneMissingTheBoxHasNoOutline) {
  const core::Grid g = box(core::kIdentity3);
  EXPECT_TRUE(render::planeBoxOutline(g, g.centreLps() + Vec3{0, 0, 100}, {0, 0, 1}).empty());
}

}  // namespace
