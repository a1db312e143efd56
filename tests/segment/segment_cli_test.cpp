// sightline-cli segment end to end: analytic phantoms written as real DICOM (oblique,
// anisotropic, smooth edges, noise), segmented by the real executable from a seed and from a
// ray; the label NRRD against the analytic labelmap, the STL closed and enclosing the label's
// volume, the SEG passing dciodvfy and read back (dcmseg) to the same voxels; the refusals.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "phantom/dicom_writer.h"
#include "segment/mesh.h"
#include "segment/seg_dicom.h"
#include "tests/segment/segment_fixture.h"
#include "tests/support/cli_run.h"

namespace fs = std::filesystem;
using namespace segtest;
using testsupport::exitedInTime;
using testsupport::ProcessResult;
using testsupport::runCli;

namespace {

// The voxels of a uchar NRRD this project wrote (raw, little endian), and its header.
std::vector<uint8_t> readLabelNrrd(const fs::path& path, std::string* header) {
  std::ifstream f(path, std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const size_t end = all.find("\n\n");
  if (end == std::string::npos) return {};
  if (header) *header = all.substr(0, end);
  return std::vector<uint8_t>(all.begin() + long(end + 2), all.end());
}

double jsonNumber(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\":";
  const size_t at = json.find(tag);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << json;
    return 0;
  }
  return std::strtod(json.c_str() + at + tag.size(), nullptr);
}

class SegmentCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(SIGHTLINE_BINARY_DIR) / "tests" / ("segment_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    phantom_ = new phantom::Phantom(sphereTouchingBone());
    phantom::SeriesOptions o;
    o.voxelize.supersample = 3;
    o.voxelize.noiseSigma = 20;
    o.voxelize.seed = 11;
    o.seriesDescription = "segment phantom";
    truth_ = new phantom::SeriesTruth(phantom::writeSeries(*phantom_, obliqueGrid({4, 0, 0}, 20, {0.7, 0.6, 1.5}, 27), o,
                                                           (dir_ / "series").string()));
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    delete phantom_;
    delete truth_;
  }
  static fs::path dir_;
  static phantom::Phantom* phantom_;
  static phantom::SeriesTruth* truth_;
};
fs::path SegmentCli::dir_;
phantom::Phantom* SegmentCli::phantom_ = nullptr;
phantom::SeriesTruth* SegmentCli::truth_ = nullptr;

TEST_F(SegmentCli, SeedToLabelMeshAndSeg) {
  const fs::path out = dir_ / "seed";
  fs::create_directories(out);
  const ProcessResult r = runCli({"segment", (dir_ / "series").string(), "--seed", "-1", "2", "1", "--json", "--out",
                                  (out / "label.nrrd").string(), "--mesh", (out / "mesh.stl").string(), "--seg",
                                  (out / "seg.dcm").string()});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::printf("%s", r.out.c_str());
  for (const char* key : {"\"seed\":[", "\"value_range\":[", "\"voxels\":", "\"volume_ml\":", "\"surface_mm2\":", "\"mean\":",
                          "\"sd\":", "\"min\":", "\"max\":", "\"max_diameter_mm\":", "\"timing\":"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;

  // The label on the series' grid, against the analytic sphere.
  std::string header;
  const std::vector<uint8_t> voxels = readLabelNrrd(out / "label.nrrd", &header);
  const core::Grid& g = truth_->grid;
  ASSERT_EQ(int64_t(voxels.size()), g.voxelCount());
  EXPECT_NE(header.find("type: uchar"), std::string::npos);
  EXPECT_NE(header.find("space: left-posterior-superior"), std::string::npos);
  segment::LabelMap label(g);
  label.voxels.assign(voxels.begin(), voxels.end());
  const Agreement a = agreement(label, *phantom_, "vessel");
  const double truthMm3 = sphereVolumeMm3(kSphereRadius);
  const double volumeMl = jsonNumber(r.out, "volume_ml");
  EXPECT_NEAR(volumeMl * 1000, truthMm3, 0.03 * truthMm3);
  EXPECT_NEAR(double(a.labelVoxels) * segment::voxelVolumeMm3(g), volumeMl * 1000, 1e-6 * truthMm3);
  EXPECT_GE(a.dice, 0.93);
  EXPECT_LT(double(a.takenFromOthers), 0.005 * double(a.truthVoxels));

  // The STL: closed, consistently oriented, enclosing the label's volume.
  const segment::Mesh mesh = segment::readStl((out / "mesh.stl").string());
  EXPECT_EQ(segment::openOrInconsistentEdges(mesh), 0);
  EXPECT_NEAR(segment::enclosedVolumeMm3(mesh), volumeMl * 1000, 0.03 * volumeMl * 1000);

  // The SEG: dciodvfy finds no error; dcmseg reads back the same voxels.
  if (std::system("command -v dciodvfy > /dev/null 2>&1") == 0) {
    const std::string log = (out / "dciodvfy.txt").string();
    std::system(("dciodvfy " + (out / "seg.dcm").string() + " > " + log + " 2>&1").c_str());
    std::ifstream f(log);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("Error"), std::string::npos) << text;
  } else {
    std::printf("dciodvfy not installed: SEG validation skipped\n");
  }
  const segment::LabelMap back = segment::readSegmentation((out / "seg.dcm").string(), g);
  EXPECT_TRUE(std::equal(back.voxels.begin(), back.voxels.end(), voxels.begin(), voxels.end()));
  // Nothing left beside the outputs.
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "label.nrrd" || name == "mesh.stl" || name == "seg.dcm" || name == "dciodvfy.txt") << name;
  }
}

TEST_F(SegmentCli, RayThroughTheSphere) {
  const ProcessResult r = runCli({"segment", (dir_ / "series").string(), "--ray", "-3", "-60", "1", "0.05", "1", "-0.02",
                                  "--preset", "ct-angio", "--json"});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const double truthMm3 = sphereVolumeMm3(kSphereRadius);
  EXPECT_NEAR(jsonNumber(r.out, "volume_ml") * 1000, truthMm3, 0.03 * truthMm3) << r.out;
}

TEST_F(SegmentCli, RefusalsWriteNothing) {
  const fs::path out = dir_ / "refused";
  fs::create_directories(out);
  const std::string series = (dir_ / "series").string();
  const std::string label = (out / "label.nrrd").string(), mesh = (out / "mesh.stl").string();
  const std::vector<std::vector<std::string>> cases = {
      // A ray that misses the volume, one through air only (nothing visible), a seed outside.
      {"segment", series, "--ray", "500", "500", "500", "0", "0", "1", "--out", label, "--mesh", mesh},
      {"segment", series, "--ray", "0", "-60", "15", "0", "1", "0", "--preset", "ct-bone", "--out", label},
      {"segment", series, "--seed", "300", "0", "0", "--out", label, "--mesh", mesh},
      // An output that cannot be written: the label would be fine, the mesh's folder is missing.
      {"segment", series, "--seed", "-1", "2", "1", "--out", label, "--mesh", (out / "no" / "mesh.stl").string()},
      {"segment", series, "--seed", "-1", "2", "1", "--out", label, "--mesh", label},
      {"segment", series},
      {"segment", series, "--seed", "0", "0", "0", "--ray", "0", "0", "0", "1", "0", "0"},
  };
  for (const auto& args : cases) {
    const ProcessResult r = runCli(args);
    ASSERT_TRUE(exitedInTime(r));
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(r.exitCode, 1) << joined << "\n" << r.out << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << joined << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(fs::is_empty(out)) << joined;
    for (const auto& e : fs::directory_iterator(out)) fs::remove_all(e.path());
  }
}

}  // namespace
