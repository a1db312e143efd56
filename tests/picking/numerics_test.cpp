// Opacity correction, compositing, transfer functions and presets against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "picking/compositing.h"
#include "picking/opacity_table.h"
#include "picking/pick.h"

using namespace picking;

TEST(OpacityCorrection, MatchesVtkPowerFormula) {
  for (double a : {0.01, 0.3, 0.9, 0.999})
    for (double r : {0.25, 0.5, 1.0, 2.0}) EXPECT_NEAR(correctOpacity(a, r), 1 - std::pow(1 - a, r), 1e-14);
  EXPECT_EQ(correctOpacity(0.0, 0.5), 0.0);
  EXPECT_EQ(correctOpacity(1.0, 1e-4), 1.0);
  EXPECT_EQ(correctOpacity(-0.2, 0.5), 0.0);
  EXPECT_EQ(correctOpacity(NAN, 0.5), 0.0);
}

// h/u ~ 1e-4: the naive power formula keeps ~12 digits; the series -r ln(1-a) (1 - r ln(1-a)/2)
// is the truth to 1e-8 relative, and log1p/expm1 must match it to 1e-12.
TEST(OpacityCorrection, TinyStepsKeepTheirPrecision) {
  for (double a : {1e-6, 0.01, 0.5}) {
    const double r = 1e-4;
    const long double l = -r * std::log1p(-static_cast<long double>(a));
    const long double truth = l - l * l / 2 + l * l * l / 6;
    EXPECT_NEAR(correctOpacity(a, r) / static_cast<double>(truth), 1.0, 1e-12) << a;
  }
}

TEST(OpacityTable, InterpolatesTheCorrectedTransferFunction) {
  PiecewiseLinear tf{{{0, 0}, {100, 0.5}}};
  const OpacityTable table(tf, 0.5, VoxelType::Int16);
  EXPECT_NEAR(table(50), correctOpacity(0.25, 0.5), 1e-15);  // on an entry
  EXPECT_NEAR(table(-20), 0.0, 0);                           // clamped below
  EXPECT_NEAR(table(400), correctOpacity(0.5, 0.5), 1e-15);  // clamped above
  // Between entries the corrected opacity is interpolated linearly, as the GPU table is.
  EXPECT_NEAR(table(50.5), correctOpacity(0.2525, 0.5), 5e-6);
}

TEST(Compositing, IdenticalSamplesFollowTheClosedForm) {
  const std::vector<double> a(50, 0.1);
  std::vector<double> acc, share;
  const double final = composite(a, acc, &share);
  for (int k = 0; k < 50; ++k) EXPECT_NEAR(acc[k], 1 - std::pow(0.9, k + 1), 1e-14);
  EXPECT_NEAR(final, 1 - std::pow(0.9, 50), 1e-14);
  EXPECT_NEAR(share[3], std::pow(0.9, 3) * 0.1, 1e-15);
}

// Very opaque, very long rays: A saturates at exactly 1, monotone, never NaN.
TEST(Compositing, SaturationStaysFiniteAndMonotone) {
  std::vector<double> a(200000, 0.7);
  a[5] = 1.0;
  std::vector<double> acc;
  EXPECT_EQ(composite(a, acc), 1.0);
  for (std::size_t k = 1; k < acc.size(); ++k) {
    ASSERT_FALSE(std::isnan(acc[k]));
    ASSERT_GE(acc[k], acc[k - 1]);
    ASSERT_LE(acc[k], 1.0);
  }
}

TEST(TransferFunction, PiecewiseLinearClampsOutsideItsPoints) {
  const PiecewiseLinear f{{{-100, 0.2}, {0, 0.0}, {100, 1.0}}};
  EXPECT_DOUBLE_EQ(f(-500), 0.2);
  EXPECT_DOUBLE_EQ(f(-50), 0.1);
  EXPECT_DOUBLE_EQ(f(25), 0.25);
  EXPECT_DOUBLE_EQ(f(1e9), 1.0);
  EXPECT_DOUBLE_EQ(PiecewiseLinear{}(3.0), 0.0);
}

TEST(Presets, TheRequiredOnesExistWithColourAndOpacity) {
  for (const char* name : {"ct-bone", "ct-soft-tissue", "ct-angio", "ct-foggy", "mr-default"}) {
    const TransferFunction tf = preset(name);
    EXPECT_EQ(tf.name, name);
    EXPECT_GE(tf.scalarOpacity.points.size(), 2u);
    EXPECT_GE(tf.color.size(), 2u);
    for (std::size_t i = 1; i < tf.scalarOpacity.points.size(); ++i)
      EXPECT_LT(tf.scalarOpacity.points[i - 1][0], tf.scalarOpacity.points[i][0]) << name;
  }
  EXPECT_GT(preset("ct-foggy").scalarOpacity(-1000), 0.0);  // a little opacity everywhere
  EXPECT_EQ(preset("ct-bone").scalarOpacity(-1000), 0.0);
  try {
    preset("ct-nope");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ct-nope"), std::string::npos);
  }
}

TEST(Methods, NamesRoundTrip) {
  for (Method m : {Method::Wysiwyp, Method::FirstHit, Method::Threshold, Method::Isovalue, Method::MaxValue,
                   Method::MaxContribution})
    EXPECT_EQ(methodFromName(methodName(m)), m);
  EXPECT_FALSE(methodFromName("best"));
  EXPECT_STREQ(missReasonText(MissReason::MissesVolume), "ray misses the volume");
}
