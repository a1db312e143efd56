// sightline-cli study end to end: the JSON summary's shape and bounds, the --out files, and
// the refusal to write into a non-empty folder that holds no earlier study output.
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct CliRun {
  int exitCode = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

CliRun runCli(const std::string& args, const fs::path& scratch) {
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = std::string("'") + SIGHTLINE_CLI + "' " + args + " >'" + out.string() + "' 2>'" +
                          err.string() + "'";
  CliRun r;
  const int status = std::system(cmd.c_str());
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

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
  const CliRun r = runCli("study --json --out '" + dir.string() + "'", scratch_);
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
  const QJsonObject full = QJsonDocument::fromJson(QByteArray::fromStdString(slurp(dir / "study.json"))).object();
  EXPECT_EQ(full["per_case"].toArray().size(), cases);
  // cases.csv: a header and one row per case and method.
  const std::string csv = slurp(dir / "cases.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + cases * static_cast<long>(methods.size()));
  EXPECT_TRUE(fs::exists(dir / "errors.csv"));

  // Writing again into its own earlier output is allowed.
  EXPECT_EQ(runCli("study --out '" + dir.string() + "'", scratch_).exitCode, 0);
}

TEST_F(StudyCli, RefusesANonEmptyUnrelatedFolderAndLeavesItAlone) {
  const fs::path dir = scratch_ / "precious";
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "keep me\n";
  const CliRun r = runCli("study --out '" + dir.string() + "'", scratch_);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_EQ(slurp(dir / "notes.txt"), "keep me\n");
}

TEST_F(StudyCli, RejectsUnknownArgumentsWithOneErrorLine) {
  const CliRun r = runCli("study --bogus", scratch_);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
}
