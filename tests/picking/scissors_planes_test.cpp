// Scissors as clip planes (picking/scissors_planes): for the outside of convex outlines the
// planes keep exactly what the per-sample test (picking::cutAway, the GPU ray caster's and the
// picker's rule) keeps, at random points, perspective and parallel; cutting inside, an
// L-shaped outline and a pentagram have no planes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "picking/scissors.h"
#include "picking/scissors_planes.h"

namespace {

using picking::Vec3;

constexpr double kPi = 3.14159265358979323846;

picking::ScissorsCut cutOf(std::vector<std::array<double, 2>> polygon, bool perspective) {
  picking::ScissorsCut cut;
  cut.originLps = {10, -5, 30};
  const double a = 0.4;
  cut.uAxis = {std::cos(a), std::sin(a), 0};
  cut.vAxis = {-std::sin(a) * 0.6, std::cos(a) * 0.6, 0.8};
  if (perspective) cut.eyeLps = cut.originLps - 400.0 * cross(cut.uAxis, cut.vAxis) + Vec3{3, -2, 1};
  cut.polygonMm = std::move(polygon);
  cut.cutInside = false;
  return cut;
}

bool kept(const std::vector<picking::ClipPlane>& planes, const Vec3& p) {
  for (const auto& c : planes)
    if (dot(p - c.pointLps, c.normal) < 0) return false;
  return true;
}

TEST(ScissorsPlanes, ConvexOutsideCutsKeepWhatThePerSampleTestKeeps) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0, 1), box(-120, 120);
  for (int trial = 0; trial < 40; ++trial) {
    // A convex outline: points on an ellipse at sorted random angles, with points along its
    // edges (as a dragged outline has), either way round.
    std::vector<double> angles;
    for (int k = 0; k < 3 + trial % 9; ++k) angles.push_back(2 * kPi * unit(rng));
    std::sort(angles.begin(), angles.end());
    if (trial % 2) std::reverse(angles.begin(), angles.end());
    std::vector<std::array<double, 2>> corners;
    for (double t : angles) corners.push_back({40 * std::cos(t) + 3, 25 * std::sin(t) - 2});
    std::vector<std::array<double, 2>> outline;
    for (size_t k = 0; k < corners.size(); ++k)
      for (int s = 0; s < 5; ++s) {
        const auto &a = corners[k], &b = corners[(k + 1) % corners.size()];
        outline.push_back({a[0] + (b[0] - a[0]) * s / 5.0, a[1] + (b[1] - a[1]) * s / 5.0});
      }
    for (bool perspective : {true, false}) {
      const picking::ScissorsCut cut = cutOf(outline, perspective);
      const auto planes = picking::keptByClipPlanes(cut);
      // Three corners at sorted angles can be nearly collinear: then no clean triangle.
      if (!planes) {
        ADD_FAILURE() << "no planes for convex outline " << trial;
        continue;
      }
      EXPECT_EQ(planes->size(), corners.size()) << "one plane per corner-to-corner edge";
      int disagree = 0, inside = 0;
      for (int k = 0; k < 4000; ++k) {
        const Vec3 p = cut.originLps + Vec3{box(rng), box(rng), box(rng)};
        const bool keptByCut = !picking::cutAway(cut, p);
        inside += keptByCut;
        disagree += keptByCut != kept(*planes, p);
      }
      EXPECT_EQ(disagree, 0) << "trial " << trial << (perspective ? " perspective" : " parallel");
      EXPECT_GT(inside, 0);
    }
  }
}

TEST(ScissorsPlanes, CutsNoPlanesCanKeepHaveNone) {
  const std::vector<std::array<double, 2>> square{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  picking::ScissorsCut inside = cutOf(square, true);
  inside.cutInside = true;
  EXPECT_FALSE(picking::keptByClipPlanes(inside).has_value()) << "cutting inside keeps a union";
  EXPECT_TRUE(picking::keptByClipPlanes(cutOf(square, true)).has_value());
  const std::vector<std::array<double, 2>> ell{{-10, -10}, {10, -10}, {10, 0}, {0, 0}, {0, 10}, {-10, 10}};
  EXPECT_FALSE(picking::keptByClipPlanes(cutOf(ell, false)).has_value()) << "not convex";
  std::vector<std::array<double, 2>> star;
  for (int k = 0; k < 5; ++k) star.push_back({20 * std::cos(4 * kPi * k / 5), 20 * std::sin(4 * kPi * k / 5)});
  EXPECT_FALSE(picking::keptByClipPlanes(cutOf(star, true)).has_value()) << "a pentagram turns twice";
}

}  // namespace
