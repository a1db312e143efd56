// render::SlicePlane against the geometry it must have, derived here by hand: the point on
// the plane, axes perpendicular to the normal and to each other, up's projection pointing up
// in the image, radiological patient views, the default up rule and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render/slice_plane.h"

namespace {

using render::makeSlicePlane;
using render::SlicePlane;
using render::Vec3;

void expectNear(const Vec3& a, const Vec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(SlicePlane, PatientViewsAreRadiological) {
  // docs/mpr.md: axial seen from the feet (R on the left, A up), coronal from the front
  // (R left, S up), sagittal from the patient's left (A left, S up).
  const SlicePlane axial = makeSlicePlane({0, 0, 0}, {0, 0, 1}, std::nullopt, 8, 8, 1);
  expectNear(axial.rightLps, {1, 0, 0}, 1e-15);
  expectNear(axial.upLps, {0, -1, 0}, 1e-15);
  const SlicePlane coronal = makeSlicePlane({0, 0, 0}, {0, 1, 0}, std::nullopt, 8, 8, 1);
  expectNear(coronal.rightLps, {1, 0, 0}, 1e-15);
  expectNear(coronal.upLps, {0, 0, 1}, 1e-15);
  const SlicePlane sagittal = makeSlicePlane({0, 0, 0}, {-1, 0, 0}, std::nullopt, 8, 8, 1);
  expectNear(sagittal.rightLps, {0, 1, 0}, 1e-15);
  expectNear(sagittal.upLps, {0, 0, 1}, 1e-15);
}

TEST(SlicePlane, DefaultUpIsSuperiorExceptForAxialLikePlanes) {
  // 30 degrees from superior towards anterior: nearest the S-I axis, so anterior is up.
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  EXPECT_GT(dot(makeSlicePlane({}, {0, -s, c}, std::nullopt, 4, 4, 1).upLps, Vec3{0, -1, 0}), 0.8);
  // 60 degrees: nearest the A-P axis, a coronal-like plane, superior is up.
  EXPECT_GT(dot(makeSlicePlane({}, {0, -c, s}, std::nullopt, 4, 4, 1).upLps, Vec3{0, 0, 1}), 0.8);
  EXPECT_GT(dot(makeSlicePlane({}, {c, 0, s}, std::nullopt, 4, 4, 1).upLps, Vec3{0, 0, 1}), 0.8);
}

TEST(SlicePlane, GeometryIsExactForRandomPlanes) {
  std::mt19937 random(14);
  std::uniform_real_distribution<double> coordinate(-200, 200), direction(-1, 1);
  for (int trial = 0; trial < 500; ++trial) {
    const Vec3 point{coordinate(random), coordinate(random), coordinate(random)};
    const Vec3 normal{direction(random), direction(random), direction(random)};
    const Vec3 up{direction(random), direction(random), direction(random)};
    if (norm(normal) < 0.1 || norm(up) < 0.1 || norm(cross(normalized(normal), normalized(up))) < 0.05) continue;
    const int width = 1 + trial % 300, height = 1 + (trial * 7) % 200;
    const double pixel = 0.1 + 0.01 * (trial % 150);
    const SlicePlane p = makeSlicePlane(point, normal, up, width, height, pixel);
    const Vec3 n = normalized(normal);
    // The point is the image's centre and on the plane.
    expectNear(p.pixelToLps(0.5 * (width - 1), 0.5 * (height - 1)), point, 0.01);
    // Every corner pixel lies on the plane: zero offset along the given normal.
    for (double col : {0.0, width - 1.0})
      for (double row : {0.0, height - 1.0}) EXPECT_NEAR(dot(p.pixelToLps(col, row) - point, n), 0, 0.01);
    // Axes: unit, perpendicular to the normal and to each other; right x up faces the viewer.
    EXPECT_NEAR(norm(p.rightLps), 1, 1e-12);
    EXPECT_NEAR(norm(p.upLps), 1, 1e-12);
    EXPECT_NEAR(dot(p.rightLps, n), 0, 1e-12);
    EXPECT_NEAR(dot(p.upLps, n), 0, 1e-12);
    EXPECT_NEAR(dot(p.rightLps, p.upLps), 0, 1e-12);
    expectNear(cross(p.rightLps, p.upLps), -1.0 * n, 1e-12);
    // Up's projection points up: from the bottom row to the top row, along up.
    const Vec3 upwards = p.pixelToLps(0, 0) - p.pixelToLps(0, height - 1);
    if (height > 1) {
      EXPECT_GT(dot(upwards, up), 0);
      EXPECT_NEAR(norm(cross(upwards, up - dot(up, n) * n)), 0, 1e-6 * norm(upwards));
    }
    // Neighbouring pixels are pixelMm apart; lpsToPixel inverts pixelToLps.
    EXPECT_NEAR(norm(p.pixelToLps(1, 0) - p.pixelToLps(0, 0)), pixel, 1e-9);
    EXPECT_NEAR(norm(p.pixelToLps(0, 1) - p.pixelToLps(0, 0)), pixel, 1e-9);
    double col = 0, row = 0;
    p.lpsToPixel(p.pixelToLps(3.25, 7.5) + 4.0 * n, col, row);
    EXPECT_NEAR(col, 3.25, 1e-9);
    EXPECT_NEAR(row, 7.5, 1e-9);
    // Scrolling moves the plane along its own normal, nothing else.
    const SlicePlane moved = render::movedAlongNormal(p, 2.5);
    expectNear(moved.centreLps, point + 2.5 * n, 1e-12);
    expectNear(moved.rightLps, p.rightLps, 0);
  }
}

TEST(SlicePlane, RefusesBadInput) {
  const Vec3 p{0, 0, 0};
  EXPECT_THROW(makeSlicePlane(p, {0, 0, 0}, std::nullopt, 8, 8, 1), std::invalid_argument);
  EXPECT_THROW(makeSlicePlane(p, {NAN, 0, 1}, std::nullopt, 8, 8, 1), std::invalid_argument);
  EXPECT_THROW(makeSlicePlane(p, {0, 0, 1}, Vec3{0, 0, 0}, 8, 8, 1), std::invalid_argument);
  EXPECT_THROW(makeSlicePlane(p, {0, 0, 1}, Vec3{0, 0, -3}, 8, 8, 1), std::invalid_argument);
  // Half a degree from the normal is parallel; two degrees is not.
  EXPECT_THROW(makeSlicePlane(p, {0, 0, 1}, Vec3{std::sin(0.5 * M_PI / 180), 0, 1}, 8, 8, 1), std::invalid_argument);
  EXPECT_NO_THROW(makeSlicePlane(p, {0, 0, 1}, Vec3{std::tan(2 * M_PI / 180), 0, 1}, 8, 8, 1));
  EXPECT_THROW(makeSlicePlane(p, {0, 0, 1}, std::nullopt, 0, 8, 1), std::invalid_argument);
  EXPECT_THROW(makeSlicePlane(p, {0, 0, 1}, std::nullopt, 8, render::kMaxSlicePixels + 1, 1), std::invalid_argument);
  EXPECT_THROW(makeSlicePlane(p, {0, 0, 1}, std::nullopt, 8, 8, 0), std::invalid_argument);
  EXPECT_THROW(makeSlicePlane(p, {0, 0, 1}, std::nullopt, 8, 8, -1), std::invalid_argument);
  EXPECT_THROW(makeSlicePlane({INFINITY, 0, 0}, {0, 0, 1}, std::nullopt, 8, 8, 1), std::invalid_argument);
}

}  // namespace
