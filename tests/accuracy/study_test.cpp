// The whole pick study, run once, checked against the analytic truth and the targets of
// issue 7 (WYSIWYP within tolerance in at least 89% of the cases, ahead of every baseline).
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "accuracy/cases.h"
#include "accuracy/evaluation.h"
#include "accuracy/truth.h"
#include "tests/support/test_data.h"

using namespace accuracy;

namespace {

struct Study {
  std::vector<StudyCase> cases = buildCases(testsupport::testDataDir());
  StudyResult result = evaluate(cases);
};

const Study& theStudy() {
  static const Study s;
  return s;
}

const MethodSummary& summaryOf(const std::string& key) {
  for (const MethodSummary& s : theStudy().result.summaries)
    if (s.key == key) return s;
  throw std::logic_error("no method " + key);
}

}  // namespace

TEST(Study, HasAtLeast36UniquelyNamedCasesInEveryFamily) {
  const auto& cases = theStudy().cases;
  EXPECT_GE(cases.size(), 36u);
  std::set<std::string> names, categories;
  for (const StudyCase& c : cases) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate case " << c.name;
    categories.insert(c.category);
  }
  for (const char* family : {"transparent-shells", "foggy-tf", "faint-vessels", "capillaries", "vortex-tube",
                             "noisy-mr", "hidden-bright", "demo-anatomy", "oblique", "anisotropic"})
    EXPECT_TRUE(categories.count(family)) << family;
}

TEST(Study, RealVolumesJoinWhenTheSharedDataIsThere) {
  if (realVolumeCases(testsupport::testDataDir()).empty())
    GTEST_SKIP() << "no volumes under SIGHTLINE_DATA ('" << testsupport::testDataDir() << "'): real-volume cases not run";
  std::set<std::string> categories;
  for (const StudyCase& c : theStudy().cases) categories.insert(c.category);
  EXPECT_TRUE(categories.count("real-volumes"));
}

// The truth each case was designed around is the one the exact compositing finds, and it
// lies on the ray inside the volume with a tolerance no finer than the voxels.
TEST(Study, EveryTruthIsTheDesignedStructureOnTheRayInsideTheVolume) {
  for (const StudyCase& c : theStudy().cases) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(c.truth.structure, c.designedStructure);
    EXPECT_NEAR(core::norm(c.ray.direction), 1.0, 1e-12);
    const auto span = volumeSpan(c.scene.volume, c.ray);
    ASSERT_TRUE(span);
    EXPECT_GE(c.truth.sFrontMm, span->enterMm - 1e-9);
    EXPECT_LE(c.truth.sBackMm, span->exitMm + 1e-9);
    EXPECT_GT(c.truth.thicknessMm(), 0);
    EXPECT_GT(c.truth.contribution, c.truth.runnerUpContribution);
    const auto& s = c.scene.volume.grid.spacingMm;
    EXPECT_GE(c.toleranceMm, std::max({s.x, s.y, s.z}));
  }
}

TEST(Study, ScoringAcceptsTheTruthAndRejectsAPickTwoTolerancesAway) {
  for (const StudyCase& c : theStudy().cases) {
    SCOPED_TRACE(c.name);
    picking::PickResult p;
    p.hit = true;
    p.s = c.truth.sFrontMm;
    EXPECT_TRUE(score(c, p, Reference::Front).within);
    p.s = c.truth.sCentreMm();
    EXPECT_TRUE(score(c, p, Reference::Centre).within);
    p.s = c.truth.sFrontMm - 2 * c.toleranceMm;  // in front of the structure
    EXPECT_FALSE(score(c, p, Reference::Nearer).within);
    p.hit = false;
    EXPECT_FALSE(score(c, p, Reference::Nearer).within);
  }
}

TEST(Study, WysiwypIsWithinToleranceInAtLeast89PercentAndAheadOfEveryBaseline) {
  for (const MethodSummary& s : theStudy().result.summaries)
    std::printf("%-17s within %2d/%2d (%.2f)  misses %2d  median %.2f mm  p90 %.2f mm\n", s.key.c_str(), s.within,
                s.cases, s.withinShare, s.misses, s.medianErrorMm, s.p90ErrorMm);
  const auto& cases = theStudy().cases;
  const auto& results = theStudy().result;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (!results.cases[i].outcomes[0].within)
      std::printf("wysiwyp outside tolerance: %s (error %.2f mm, tolerance %.2f mm)\n", cases[i].name.c_str(),
                  results.cases[i].outcomes[0].errorMm, cases[i].toleranceMm);
  const MethodSummary& w = summaryOf("wysiwyp");
  EXPECT_GE(w.withinShare, 0.89);
  for (const char* baseline : {"first-hit", "threshold", "isovalue", "max-value", "max-contribution"})
    EXPECT_GT(w.withinShare, summaryOf(baseline).withinShare) << baseline;
}
