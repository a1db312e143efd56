// sightline-cli study end to end: the JSON summary's shape and bounds, the --out files, and
// the refusal to write into a non-empty folder that holds no earlier study output.
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/cli_run.h"
#include "tests/support/file_text.h"

namespace fs = std::filesystem;
using testsupport::exitedInTime;
using testsupport::fileText;
using testsupport::ProcessResult;
using testsupport::runCli;

namespace {

class StudyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::temp_directory_path() / ("sightline-study-cli-" + std::to_string(::getpid()));
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
  }
  void TearDown() override { fs::remove_all(scratch_); }
  fs::path scratch_;
};

}  // namespace

TEST_F(StudyCli, JsonSummaryHasEveryMethodWithSharesInRangeAndOutWritesEveryCase) {
  const fs::path dir = scratch_ / "study";
  const ProcessResult r = runCli({"study", "--json", "--out", dir.string()});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
  const int cases = o["cases"].toInt();
  EXPECT_GE(cases, 36);
  const QJsonObject methods = o["methods"].toObject();
  for (const char* m : {"wysiwyp", "first-hit", "threshold", "isovalue", "max-value", "max-contribution"}) {
    ASSERT_TRUE(methods.contains(m)) << m;
    const double share = methods[m].toObject()["within_tolerance"].toDouble(-1);
    EXPECT_GE(share, 0.0) << m;
    EXPECT_LE(share, 1.0) << m;
    EXPECT_NEAR(share * cases, methods[m].toObject()["within"].toInt(), 1e-9) << m;
  }
  const QJsonObject full = QJsonDocument::fromJson(QByteArray::fromStdString(fileText((dir / "study.json").string()))).object();
  EXPECT_EQ(full["per_case"].toArray().size(), cases);
  // cases.csv: a header and one row per case and method.
  const std::string csv = fileText((dir / "cases.csv").string());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + cases * static_cast<long>(methods.size()));
  EXPECT_TRUE(fs::exists(dir / "errors.csv"));

  // Writing again into its own earlier output is allowed.
  const ProcessResult again = runCli({"study", "--out", dir.string()});
  EXPECT_TRUE(exitedInTime(again));
  EXPECT_EQ(again.exitCode, 0) << again.err;
}

TEST_F(StudyCli, RefusesANonEmptyUnrelatedFolderAndLeavesItAlone) {
  const fs::path dir = scratch_ / "precious";
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "keep me\n";
  const ProcessResult r = runCli({"study", "--out", dir.string()});
  EXPECT_TRUE(exitedInTime(r));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_EQ(fileText((dir / "notes.txt").string()), "keep me\n");
}

TEST_F(StudyCli, RejectsUnknownArgumentsWithOneErrorLine) {
  const ProcessResult r = runCli({"study", "--bogus"});
  EXPECT_TRUE(exitedInTime(r));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}
