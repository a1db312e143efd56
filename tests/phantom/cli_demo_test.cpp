// `sightline-cli demo OUTDIR` end to end: the real executable writes the demo study, the
// files read back (GDCM) as demoStudy()'s voxels on demoGrid(), and it never writes into a
// non-empty folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/dicom_tags.h"
#include "phantom/anatomy.h"
#include "tests/phantom/dicom_read_back.h"
#include "tests/support/cli_run.h"
#include "tests/support/file_text.h"

namespace phantom {
namespace {

namespace fs = std::filesystem;
using testsupport::exitedInTime;
using testsupport::fileText;
using testsupport::ProcessResult;
using testsupport::runCli;

class CliDemoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sightline-cli-demo-" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path root_;
};

size_t countFiles(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST_F(CliDemoTest, WritesTheDemoStudyAsOneCtSeries) {
  const fs::path out = root_ / "new" / "demo";
  const ProcessResult r = runCli({"demo", out.string()});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 160 files"), std::string::npos) << r.out;
  const core::Grid g = demoGrid();
  ASSERT_EQ(countFiles(out), static_cast<size_t>(g.dims[2]));

  // Slice k = 80 (instance 81): position, orientation, spacing and HU of demoStudy().
  const test::ReadSlice s = test::readSlice((out / "IM0081.dcm").string());
  EXPECT_EQ(s.columns, g.dims[0]);
  EXPECT_EQ(s.rows, g.dims[1]);
  EXPECT_EQ(s.text(core::tag::Modality), "CT");
  EXPECT_EQ(s.decimals(core::tag::ImagePositionPatient), (std::vector<double>{-191.25, -191.25, -159 + 2 * 80}));
  EXPECT_EQ(s.decimals(core::tag::ImageOrientationPatient), (std::vector<double>{1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(s.decimals(core::tag::PixelSpacing), (std::vector<double>{1.5, 1.5}));
  const double intercept = s.decimals(core::tag::RescaleIntercept).at(0), slope = s.decimals(core::tag::RescaleSlope).at(0);
  const Voxels v = demoStudy();
  int body = 0;
  for (int j = 0; j < g.dims[1]; ++j)
    for (int i = 0; i < g.dims[0]; ++i) {
      const double hu = s.storedValues[i + g.dims[0] * j] * slope + intercept;
      // Air below -1024 HU is clipped by the unsigned 12-bit storage, as on scanners.
      ASSERT_EQ(hu, std::max(-1024.0, v.at(i, j, 80))) << i << " " << j;
      body += hu > -200;
    }
  EXPECT_GT(body, 20000);  // the body fills a good part of the slice
}

TEST_F(CliDemoTest, RefusesNonEmptyFoldersAndBadArguments) {
  const fs::path full = root_ / "full";
  fs::create_directories(full);
  std::ofstream(full / "mine.txt") << "user data";
  ProcessResult r = runCli({"demo", full.string()});
  EXPECT_TRUE(exitedInTime(r));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1);  // one line
  EXPECT_EQ(countFiles(full), 1u);
  EXPECT_EQ(fileText((full / "mine.txt").string()), "user data");

  r = runCli({"demo", (full / "mine.txt").string()});
  EXPECT_TRUE(exitedInTime(r));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;

  r = runCli({"demo"});
  EXPECT_TRUE(exitedInTime(r));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
}

}  // namespace
}  // namespace phantom
