// Cross-sections perpendicular to a curve: a tube's diameter and area, and an elliptic
// tube's minimum and maximum diameter.
#include <gtest/gtest.h>

#include "reformat/cross_section.h"
#include "tube_volume.h"

using namespace reformat;
using namespace reformat_test;

namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(CrossSection, HelixTubeDiameterAndAreaAlongTheCurve) {
  const TubeVolume& v = helixTube();
  const picking::Polyline line = sampled(helixAxis(), 800);
  const double length = picking::arcLength(line);
  for (int k = 1; k < 10; ++k) {
    const CrossSection cs = crossSection(v.view(), line, length * k / 10, {});
    ASSERT_TRUE(cs.lumen.valid) << k;
    EXPECT_NEAR(cs.lumen.levelValue, 0.5 * kLumen, 0.05 * kLumen);
    EXPECT_NEAR(cs.lumen.minDiameterMm, 2 * kRadius, 0.5 * v.finestMm()) << k;
    EXPECT_NEAR(cs.lumen.maxDiameterMm, 2 * kRadius, 0.5 * v.finestMm()) << k;
    // Area within what half a voxel either way of the radius allows.
    EXPECT_GT(cs.lumen.areaMm2, kPi * std::pow(kRadius - 0.5 * v.finestMm(), 2)) << k;
    EXPECT_LT(cs.lumen.areaMm2, kPi * std::pow(kRadius + 0.5 * v.finestMm(), 2)) << k;
    EXPECT_LE(cs.lumen.offCentreMm, 0.5 * v.finestMm()) << k;
    EXPECT_NEAR(cs.arcLengthMm, length * k / 10, 1e-9);
    // The image's centre pixel is the curve point: inside the lumen.
    EXPECT_GT(cs.image.at(cs.image.width / 2, cs.image.height / 2), 0.9 * kLumen);
  }
}

TEST(CrossSection, EllipticTubeMinimumAndMaximumDiameter) {
  // Radii 2.5 and 4 mm about an oblique straight axis.
  const phantom::Frame f = phantom::frameAlong({0, 0, 0}, {0.2, 0.4, 1});
  phantom::Phantom p;
  p.add(phantom::EllipticCylinder{f, 2.5, 4, 20}, kLumen, "ellipse");
  const TubeVolume v = tubeVolume(p, obliqueGrid(16, {0.5, 0.5, 0.8}, rotation({2, 1, 0}, 15)));
  const Vec3 w = core::mul(f.axes, {0, 0, 1});
  const CrossSection cs = crossSection(v.view(), {Vec3{} - 10.0 * w, 10.0 * w}, 10, {});
  ASSERT_TRUE(cs.lumen.valid);
  EXPECT_NEAR(cs.lumen.minDiameterMm, 5, 0.5 * v.finestMm());
  EXPECT_NEAR(cs.lumen.maxDiameterMm, 8, 0.5 * v.finestMm());
  EXPECT_NEAR(cs.lumen.areaMm2, kPi * 2.5 * 4, 0.05 * kPi * 2.5 * 4);
}

TEST(CrossSection, NoLumenOutsideTheVolumeOrInTheBackground) {
  phantom::Phantom p;
  p.add(phantom::Cylinder{{0, 0, -10}, {0, 0, 10}, kRadius}, kLumen, "tube");
  const TubeVolume v = tubeVolume(p, obliqueGrid(12, {1, 1, 1}, rotation({0, 0, 1}, 0)));
  EXPECT_FALSE(crossSection(v.view(), {{100, 0, -5}, {100, 0, 5}}, 5, {}).lumen.valid);
  EXPECT_FALSE(crossSection(v.view(), {{8, 0, -5}, {8, 0, 5}}, 5, {}).lumen.valid);
  EXPECT_THROW(crossSection(v.view(), {{0, 0, 0}}, 0, {}), std::invalid_argument);
  EXPECT_THROW(crossSection(v.view(), {{0, 0, 0}, {0, 0, 1}}, NAN, {}), std::invalid_argument);
}

}  // namespace
