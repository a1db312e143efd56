// sightline-cli info and pick, run as real processes on every case of the broken-input
// corpus: the expected message, no crash, no hang, and the input folder unchanged.
#include <gtest/gtest.h>

#include "tests/reliability/broken_corpus.h"
#include "tests/reliability/cli_expectations.h"
#include "tests/reliability/folder_hash.h"

namespace reliability {
namespace {

class BrokenInput : public ::testing::TestWithParam<BrokenCase> {};

void expectOutcome(const BrokenCase& c, const ProcessResult& r) {
  switch (c.expect) {
    case Expect::Error:
      EXPECT_TRUE(failedWith(r, c.message));
      break;
    case Expect::Warning:
      EXPECT_TRUE(warnedWith(r, c.message));
      break;
    case Expect::Loads:
      EXPECT_TRUE(endedCleanly(r) && r.exitCode == 0) << r.summary();
      break;
  }
}

TEST_P(BrokenInput, InfoAndPickGiveAClearMessageAndLeaveTheInputUntouched) {
  const BrokenCase& c = GetParam();
  const std::string dir = scratchFolder("cli-" + c.name);
  const std::string path = c.build(dir);
  const FolderFingerprint before = fingerprint(dir);

  const ProcessResult info = runCli({"info", path, "--stats"});
  SCOPED_TRACE("info stdout: " + info.out + "\ninfo stderr: " + info.err);
  expectOutcome(c, info);

  std::vector<std::string> pickArgs{"pick", path};
  for (const std::string& a : rayThroughSmallSeries()) pickArgs.push_back(a);
  const ProcessResult pick = runCli(pickArgs);
  SCOPED_TRACE("pick stdout: " + pick.out + "\npick stderr: " + pick.err);
  expectOutcome(c, pick);

  EXPECT_EQ(differences(before, fingerprint(dir)), "");
}

INSTANTIATE_TEST_SUITE_P(Corpus, BrokenInput, ::testing::ValuesIn(brokenCases()),
                         [](const ::testing::TestParamInfo<BrokenCase>& i) { return i.param.name; });

// The corpus itself is sound: the undamaged small series loads, and pick hits the ball
// (so the Loads/Warning expectations above are not passing on a program that rejects all).
TEST(BrokenInputControl, UndamagedSeriesLoadsAndPicks) {
  const std::string dir = scratchFolder("control");
  writeSmallSeries(dir);
  const ProcessResult info = runCli({"info", dir, "--stats"});
  ASSERT_TRUE(endedCleanly(info));
  EXPECT_EQ(info.exitCode, 0) << info.summary();
  EXPECT_NE(info.out.find("16 x 16 x 8"), std::string::npos) << info.out;
  std::vector<std::string> pickArgs{"pick", dir, "--method", "first-hit"};
  for (const std::string& a : rayThroughSmallSeries()) pickArgs.push_back(a);
  const ProcessResult pick = runCli(pickArgs);
  ASSERT_TRUE(endedCleanly(pick));
  EXPECT_EQ(pick.exitCode, 0) << pick.summary();
  EXPECT_EQ(pick.out.find("no pick"), std::string::npos) << pick.out;
}

}  // namespace
}  // namespace reliability
