// Double-oblique MPR geometry: rotating in one pane by a known angle turns the other two
// normals by exactly that angle about the pane's normal, leaves the pane alone, keeps the
// three normals orthonormal (also after thousands of small drags) and resets exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render/oblique_frame.h"

namespace {

using render::MprPane;
using render::ObliqueFrame;
using render::Vec3;

constexpr MprPane kPanes[] = {MprPane::Axial, MprPane::Coronal, MprPane::Sagittal};

double angleBetweenDeg(const Vec3& a, const Vec3& b) {
  return std::atan2(norm(cross(a, b)), dot(a, b)) * 180 / M_PI;
}

void expectOrthonormal(const ObliqueFrame& f) {
  for (MprPane p : kPanes) {
    EXPECT_NEAR(norm(f.normal(p)), 1, 1e-12);
    EXPECT_NEAR(norm(f.up(p)), 1, 1e-12);
    EXPECT_NEAR(dot(f.normal(p), f.up(p)), 0, 1e-12);
    for (MprPane q : kPanes) {
      if (q != p) {
        EXPECT_NEAR(dot(f.normal(p), f.normal(q)), 0, 1e-12);
      }
    }
  }
}

TEST(ObliqueFrame, StartsAtThePatientPlanes) {
  const ObliqueFrame f;
  EXPECT_FALSE(f.oblique());
  // The same planes as render::makeSlicePlane's radiological views.
  const render::SlicePlane axial = f.plane(MprPane::Axial, {}, 8, 8, 1);
  EXPECT_NEAR(norm(axial.rightLps - Vec3{1, 0, 0}), 0, 1e-15);
  EXPECT_NEAR(norm(axial.upLps - Vec3{0, -1, 0}), 0, 1e-15);
  EXPECT_NEAR(norm(f.plane(MprPane::Sagittal, {}, 8, 8, 1).rightLps - Vec3{0, 1, 0}), 0, 1e-15);
  // The axial pane's crosshair lines: the coronal plane cuts it left-right, the sagittal up-down.
  EXPECT_NEAR(std::abs(dot(f.lineDirection(MprPane::Axial, MprPane::Coronal), Vec3{1, 0, 0})), 1, 1e-15);
  EXPECT_NEAR(std::abs(dot(f.lineDirection(MprPane::Axial, MprPane::Sagittal), Vec3{0, 1, 0})), 1, 1e-15);
}

TEST(ObliqueFrame, RotatingTurnsTheOtherNormalsByTheAngle) {
  for (MprPane pane : kPanes)
    for (double angle : {-70.0, -12.5, 0.5, 30.0, 89.0}) {
      ObliqueFrame f;
      f.rotate(MprPane::Coronal, 17);  // start from an oblique frame
      const ObliqueFrame before = f;
      f.rotate(pane, angle);
      for (MprPane q : kPanes) {
        if (q == pane) {
          EXPECT_EQ(f.normal(q).x, before.normal(q).x);
          EXPECT_NEAR(norm(f.up(q) - before.up(q)), 0, 1e-15);
          continue;
        }
        EXPECT_NEAR(angleBetweenDeg(before.normal(q), f.normal(q)), std::abs(angle), 1e-9);
        // About the pane's normal: what is seen in the pane turns, counter-clockwise for a
        // positive angle (right x up faces that pane's viewer, i.e. -normal).
        const Vec3 turn = cross(before.normal(q), f.normal(q));
        EXPECT_NEAR(norm(cross(turn, before.normal(pane))), 0, 1e-9);
        EXPECT_GT(dot(turn, -1.0 * before.normal(pane)) * angle, 0);
        // The crosshair line of q in the pane turns by the angle too.
        EXPECT_NEAR(angleBetweenDeg(before.lineDirection(pane, q), f.lineDirection(pane, q)), std::abs(angle), 1e-9);
      }
      expectOrthonormal(f);
      EXPECT_TRUE(f.oblique());
    }
}

TEST(ObliqueFrame, ManySmallDragsStayOrthonormalAndResetIsExact) {
  ObliqueFrame f;
  std::mt19937 random(14);
  std::uniform_real_distribution<double> angle(-3, 3);
  std::uniform_int_distribution<int> pane(0, 2);
  for (int i = 0; i < 5000; ++i) f.rotate(kPanes[pane(random)], angle(random));
  expectOrthonormal(f);
  // A drag there and back again returns to where it started.
  const ObliqueFrame before = f;
  f.rotate(MprPane::Sagittal, 33);
  f.rotate(MprPane::Sagittal, -33);
  for (MprPane p : kPanes) EXPECT_NEAR(norm(f.normal(p) - before.normal(p)), 0, 1e-12);
  f.reset();
  EXPECT_FALSE(f.oblique());
  EXPECT_EQ(f.normal(MprPane::Axial).z, 1.0);
}

TEST(Rotated, IsRodrigues) {
  const Vec3 v = render::rotated({1, 0, 0}, {0, 0, 1}, 90);
  EXPECT_NEAR(norm(v - Vec3{0, 1, 0}), 0, 1e-15);
}

}  // namespace
