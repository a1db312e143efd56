// Quality <-> sample distance: the factors the docs name, and matching that survives the
// last-bit differences of a distance read back from a file, but not a different distance.
#include <gtest/gtest.h>

#include <cmath>

#include "render/sample_quality.h"

namespace {

using render::Quality;

TEST(SampleQuality, DistancesAreTwoOneAndAHalfTheSmallestSpacing) {
  EXPECT_DOUBLE_EQ(render::sampleDistanceMm(Quality::Fast, 0.7), 1.4);
  EXPECT_DOUBLE_EQ(render::sampleDistanceMm(Quality::Normal, 0.7), 0.7);
  EXPECT_DOUBLE_EQ(render::sampleDistanceMm(Quality::High, 0.7), 0.35);
}

TEST(SampleQuality, EachQualitysDistanceMatchesItBack) {
  for (double spacing : {0.1, 0.488281, 0.7, 1.0, 2.5, 5.0})
    for (Quality q : render::kQualities) EXPECT_EQ(render::qualityOf(render::sampleDistanceMm(q, spacing), spacing), q);
}

TEST(SampleQuality, ADistanceOffInTheLastBitsStillMatches) {
  // 0.1 * 3 is not 0.3 in binary: the same distance reached another way.
  const double spacing = 0.1 * 3;
  EXPECT_NE(spacing, 0.3);
  EXPECT_EQ(render::qualityOf(0.3, spacing), Quality::Normal);
  EXPECT_EQ(render::qualityOf(std::nextafter(0.6, 1.0), 0.3), Quality::Fast);
}

TEST(SampleQuality, OtherDistancesMatchNone) {
  EXPECT_FALSE(render::qualityOf(0.6, 0.5).has_value());   // 1.2 x: a TF's own
  EXPECT_FALSE(render::qualityOf(0.5001, 0.5).has_value());
  EXPECT_FALSE(render::qualityOf(0.0, 0.5).has_value());
}

}  // namespace
