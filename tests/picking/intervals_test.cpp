// WYSIWYP interval search on hand-built accumulated-opacity curves.
#include <gtest/gtest.h>

#include "picking/wysiwyp_intervals.h"

using namespace picking;

namespace {

IntervalSearch search(const std::vector<double>& accumulated, double stepMm = 1.0) {
  OpacityCurve c;
  buildCurve(accumulated, 0.0, stepMm, 1, c);
  return findIntervals(c, 1e-3);
}

}  // namespace

// A single opaque sample at s = 5: the interval brackets it within half a step each side.
TEST(Intervals, OneStepGivesOneIntervalAroundIt) {
  std::vector<double> a(12, 0.0);
  for (int k = 5; k < 12; ++k) a[k] = 0.8;
  const IntervalSearch r = search(a);
  ASSERT_EQ(r.intervals.size(), 1u);
  EXPECT_EQ(r.best, 0);
  EXPECT_EQ(r.runnerUp, -1);
  EXPECT_NEAR(r.intervals[0].s0, 4.5, 1e-12);  // the curve bends up half a step before
  EXPECT_NEAR(r.intervals[0].s1, 5.5, 1e-12);  // and flattens half a step after
  EXPECT_NEAR(r.intervals[0].jump, 0.8, 1e-12);
}

// The largest jump wins, not the steepest rise: a gradual 0.5 beats a sudden 0.3.
TEST(Intervals, LargestJumpBeatsSteepestRise) {
  std::vector<double> a = {0, 0, 0.3, 0.3, 0.3, 0.3, 0.35, 0.45, 0.55, 0.65, 0.75, 0.8, 0.8, 0.8, 0.8};
  const IntervalSearch r = search(a);
  ASSERT_EQ(r.intervals.size(), 2u);
  EXPECT_EQ(r.best, 1);
  EXPECT_NEAR(r.intervals[1].jump, 0.5, 1e-12);
  EXPECT_NEAR(r.intervals[0].jump, 0.3, 1e-12);
}

// A'' from negative straight to positive: one interval ends exactly where the next begins.
TEST(Intervals, NegativeToPositiveEndsOneAndBeginsTheNext) {
  // Rise slowing down (A'' < 0), then at once speeding up again (A'' > 0).
  std::vector<double> a = {0, 0, 0.4, 0.6, 0.68, 0.7, 0.78, 0.9, 0.93, 0.93, 0.93};
  OpacityCurve c;
  buildCurve(a, 0.0, 1.0, 1, c);
  const IntervalSearch r = findIntervals(c, 1e-3);
  ASSERT_EQ(r.intervals.size(), 2u);
  EXPECT_DOUBLE_EQ(r.intervals[0].s1, r.intervals[1].s0);
  EXPECT_LT(r.intervals[0].s0, r.intervals[0].s1);
  EXPECT_LT(r.intervals[1].s0, r.intervals[1].s1);
  // The shared bound is A'''s zero crossing, strictly between two points.
  const double u = r.intervals[1].s0 - c.firstS;
  EXPECT_GT(u - std::floor(u), 0.0);
  EXPECT_NEAR(r.intervals[0].jump + r.intervals[1].jump, c.at(r.intervals[1].s1) - c.at(r.intervals[0].s0), 1e-12);
}

// Long plateaus of exactly zero opacity between structures: every structure found once.
TEST(Intervals, PlateausSeparateStructures) {
  std::vector<double> a(300, 0.0);
  double level = 0;
  for (int k = 0; k < 300; ++k) {
    if (k == 50 || k == 150 || k == 250) level += (1 - level) * 0.4;
    a[k] = level;
  }
  const IntervalSearch r = search(a, 0.25);
  ASSERT_EQ(r.intervals.size(), 3u);
  EXPECT_EQ(r.best, 0);  // equal opacity, attenuated behind: the front one
  for (const auto& i : r.intervals) EXPECT_GT(i.jump, 0.1);
}

TEST(Intervals, EqualJumpsChooseTheFrontMost) {
  std::vector<double> a = {0, 0, 0.25, 0.25, 0.25, 0.25, 0.5, 0.5, 0.5};
  const IntervalSearch r = search(a);
  ASSERT_EQ(r.intervals.size(), 2u);
  EXPECT_DOUBLE_EQ(r.intervals[0].jump, r.intervals[1].jump);
  EXPECT_EQ(r.best, 0);
  EXPECT_EQ(r.runnerUp, 1);
}

TEST(Intervals, FullyTransparentHasNone) {
  EXPECT_TRUE(search(std::vector<double>(40, 0.0)).intervals.empty());
  EXPECT_TRUE(search({}).intervals.empty());
}

// Opaque from the first sample: the interval starts at the entry (half a step before it).
TEST(Intervals, RiseAtTheVeryFirstSample) {
  const IntervalSearch r = search({0.9, 0.99, 0.999, 0.999});
  ASSERT_FALSE(r.intervals.empty());
  EXPECT_NEAR(r.intervals[r.best].s0, -0.5, 1e-12);
  EXPECT_NEAR(r.intervals[r.best].jump, 0.999, 1e-12);
}
