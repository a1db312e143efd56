// Every solid's analytic ray spans against dense point sampling of contains().
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "phantom/model.h"

namespace phantom {
namespace {

std::vector<Solid> sampleSolids() {
  return {
      Sphere{{1, -2, 3}, 7},
      Ellipsoid{frameRotated({2, 1, -1}, 0, 35), {9, 4, 6}},
      Ellipsoid{frameAlong({0, 0, 0}, {1, 2, 3}), {3, 8, 5}},
      SphericalShell{{0, 1, 0}, 5, 8},
      Cylinder{{-6, -3, -2}, {5, 6, 4}, 3},
      EllipticCylinder{frameRotated({1, 0, 2}, 1, -20), 8, 3, 6},
      Capsule{{-5, 0, 0}, {4, 3, -6}, 2.5},
      Capsule{{1, 1, 1}, {1, 1, 1}, 4},  // degenerate: a sphere
      Box{{-4, -2, -6}, {5, 3, 1}},
      OrientedBox{frameAlong({2, -1, 0}, {1, -1, 2}), {3, 6, 2}},
  };
}

bool insideSpans(const std::vector<Span>& spans, double t) {
  for (Span s : spans)
    if (t >= s.entryMm && t <= s.exitMm) return true;
  return false;
}

double distanceToEnds(const std::vector<Span>& spans, double t) {
  double d = 1e300;
  for (Span s : spans) d = std::min({d, std::abs(t - s.entryMm), std::abs(t - s.exitMm)});
  return d;
}

TEST(PhantomShapes, SpansMatchDensePointSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double lengthMm = 60, stepMm = 0.01;
  int raysHitting = 0;
  for (const Solid& solid : sampleSolids()) {
    for (int r = 0; r < 60; ++r) {
      // Rays from outside (even r) and mostly inside (odd r), aimed near the centre.
      const double reach = r % 2 ? 3 : 20;
      const Vec3 origin{reach * u(rng), reach * u(rng), reach * u(rng)};
      const Vec3 target{4 * u(rng), 4 * u(rng), 4 * u(rng)};
      const Ray ray{origin, target - origin};
      const std::vector<Span> spans = intersect(solid, ray);
      if (!spans.empty()) ++raysHitting;
      for (size_t i = 1; i < spans.size(); ++i) EXPECT_LT(spans[i - 1].exitMm, spans[i].entryMm);
      const Vec3 dir = normalized(ray.direction);
      for (double t = 0; t <= lengthMm; t += stepMm) {
        if (distanceToEnds(spans, t) < 1e-9) continue;
        ASSERT_EQ(contains(solid, ray.originLps + t * dir), insideSpans(spans, t))
            << "solid #" << solid.index() << " ray " << r << " t=" << t;
      }
    }
  }
  EXPECT_GT(raysHitting, 400);  // the check is not vacuous
}

TEST(PhantomShapes, SpanEndsLieOnTheSurface) {
  const Ray ray{{-20, 0.5, 0.25}, {1, 0, 0}};
  const std::vector<Span> shell = intersect(SphericalShell{{0, 0, 0}, 5, 8}, ray);
  ASSERT_EQ(shell.size(), 2u);
  const double r2 = 0.5 * 0.5 + 0.25 * 0.25;
  EXPECT_NEAR(shell[0].entryMm, 20 - std::sqrt(64 - r2), 1e-12);
  EXPECT_NEAR(shell[0].exitMm, 20 - std::sqrt(25 - r2), 1e-12);
  EXPECT_NEAR(shell[1].entryMm, 20 + std::sqrt(25 - r2), 1e-12);
  EXPECT_NEAR(shell[1].exitMm, 20 + std::sqrt(64 - r2), 1e-12);
  // Direction length does not change the parameter: it is mm along the unit direction.
  const std::vector<Span> scaled = intersect(Sphere{{0, 0, 0}, 8}, {{-20, 0, 0}, {0.001, 0, 0}});
  ASSERT_EQ(scaled.size(), 1u);
  EXPECT_NEAR(scaled[0].entryMm, 12, 1e-12);
  EXPECT_NEAR(scaled[0].exitMm, 28, 1e-12);
}

TEST(PhantomShapes, RayStartingInsideEntersAtZeroAndMissesBehind) {
  const std::vector<Span> inside = intersect(Box{{-1, -1, -1}, {1, 1, 1}}, {{0, 0, 0}, {0, 0, 3}});
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_EQ(inside[0].entryMm, 0);
  EXPECT_NEAR(inside[0].exitMm, 1, 1e-15);
  EXPECT_TRUE(intersect(Sphere{{0, 0, 0}, 1}, {{0, 0, 5}, {0, 0, 1}}).empty());
  EXPECT_TRUE(intersect(Sphere{{0, 0, 0}, 1}, {{0, 0, -5}, {0, 0, 0}}).empty());
}

TEST(PhantomShapes, BoundsContainTheSolid) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20, 20);
  for (const Solid& solid : sampleSolids()) {
    const Box b = bounds(solid);
    for (int n = 0; n < 20000; ++n) {
      const Vec3 p{u(rng), u(rng), u(rng)};
      if (!contains(solid, p)) continue;
      for (int i = 0; i < 3; ++i) {
        ASSERT_GE(p[i], b.minLps[i] - 1e-9);
        ASSERT_LE(p[i], b.maxLps[i] + 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace phantom
