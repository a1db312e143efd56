// sightline-cli pick end to end: a voxelized phantom written as an NRRD volume (oblique,
// anisotropic), loaded by io, picked by the real executable; and its error paths.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/picking/picking_fixture.h"
#include "tests/support/cli_run.h"

namespace fs = std::filesystem;
using namespace picking;
using core::normalized;  // called with braced vectors, which argument-dependent lookup cannot see
using testsupport::exitedInTime;
using testsupport::ProcessResult;
using testsupport::runCli;

namespace {

class CliPick : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(SIGHTLINE_BINARY_DIR) / "tests" / ("picking_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "series");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The phantom on the grid as a little-endian int16 NRRD in LPS.
  void writeNrrd(const phantom::Voxels& v) {
    const core::Grid& g = v.grid;
    std::ofstream f(dir_ / "series" / "volume.nrrd", std::ios::binary);
    f << "NRRD0004\ntype: short\ndimension: 3\nspace: left-posterior-superior\n";
    f << "sizes: " << g.dims[0] << " " << g.dims[1] << " " << g.dims[2] << "\nspace directions:";
    f.precision(17);
    for (int a = 0; a < 3; ++a)
      f << " (" << g.direction[a] * g.spacingMm[a] << "," << g.direction[3 + a] * g.spacingMm[a] << ","
        << g.direction[6 + a] * g.spacingMm[a] << ")";
    f << "\nspace origin: (" << g.originLps.x << "," << g.originLps.y << "," << g.originLps.z << ")\n";
    f << "endian: little\nencoding: raw\n\n";
    f.write(reinterpret_cast<const char*>(v.int16Voxels.data()), std::streamsize(v.int16Voxels.size() * 2));
  }

  fs::path dir_;
};

// The numbers of a JSON array value, e.g. "front":[1,2,3] (no std::regex: GCC 12 warns
// inside it under the sanitizer build).
Vec3 jsonVec(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\":[";
  const std::size_t at = json.find(tag);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << json;
    return {};
  }
  const char* p = json.c_str() + at + tag.size();
  Vec3 v;
  for (int c = 0; c < 3; ++c) {
    char* end = nullptr;
    v[c] = std::strtod(p, &end);
    if (end == p || *end != (c < 2 ? ',' : ']')) {
      ADD_FAILURE() << "bad " << key << " in " << json;
      return {};
    }
    p = end + 1;
  }
  return v;
}

}  // namespace

TEST_F(CliPick, PicksThePhantomSphereOnAnObliqueAnisotropicVolume) {
  core::Grid g;
  g.dims = {40, 40, 24};
  g.spacingMm = {0.8, 0.8, 1.5};
  g.direction = picking_test::rotation({1, 1, 0}, 25);
  g.originLps = Vec3{10, -5, 30} - mul(g.direction, {0.8 * 19.5, 0.8 * 19.5, 1.5 * 11.5});
  phantom::Phantom p;
  p.backgroundValue = -1000;
  const Vec3 centre{10, -5, 30};
  p.add(phantom::Sphere{centre, 8}, 1000, "sphere");
  writeNrrd(picking_test::voxelize(p, g));

  const Vec3 dir = normalized({0.2, 1, -0.1});
  const Vec3 origin = centre - 60.0 * dir;
  const std::string series = (dir_ / "series").string();
  std::vector<std::string> pickRay{"pick", series, "--ray"};
  for (const double c : {origin.x, origin.y, origin.z, dir.x, dir.y, dir.z}) {
    char number[32];
    std::snprintf(number, sizeof number, "%.17g", c);
    pickRay.push_back(number);
  }
  // The pick command on the ray, followed by `options`.
  const auto pick = [&](std::vector<std::string> options) {
    options.insert(options.begin(), pickRay.begin(), pickRay.end());
    return runCli(options);
  };
  const ProcessResult r = pick({"--preset", "ct-bone", "--json"});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"hit\":true"), std::string::npos) << r.out;
  for (const char* key : {"\"jump\":", "\"runner_up_jump\":", "\"final_opacity\":"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  // The sphere's entry is 52 mm along the ray; its front pick within a voxel diagonal.
  EXPECT_LT(norm(jsonVec(r.out, "front") - (origin + 52.0 * dir)), 1.5) << r.out;
  EXPECT_LT(norm(jsonVec(r.out, "position") - jsonVec(r.out, "centre")), 1e-9);

  const ProcessResult first = pick({"--method", "first-hit", "--position", "front"});
  ASSERT_TRUE(exitedInTime(first));
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_NE(first.out.find("first-hit: ("), std::string::npos) << first.out;

  const ProcessResult miss = runCli({"pick", series, "--ray", "500", "500", "500", "1", "0", "0", "--json"});
  ASSERT_TRUE(exitedInTime(miss));
  ASSERT_EQ(miss.exitCode, 0) << miss.err;
  EXPECT_NE(miss.out.find("\"reason\":\"ray misses the volume\""), std::string::npos) << miss.out;

  const ProcessResult bench = runCli({"bench-pick", series, "--rays", "20", "--json"});
  ASSERT_TRUE(exitedInTime(bench));
  ASSERT_EQ(bench.exitCode, 0) << bench.err;
  for (const char* key : {"\"methods\"", "\"wysiwyp\"", "\"max-contribution\"", "\"touch_only\"",
                          "\"median_seconds\"", "\"axis_aligned\""})
    EXPECT_NE(bench.out.find(key), std::string::npos) << key << " in " << bench.out;

  std::ofstream(dir_ / "tf.json") << R"({"name": "t", "scalar_opacity": [[0, 0], [500, 0], [600, 0.9]]})";
  const ProcessResult tf = pick({"--tf", (dir_ / "tf.json").string(), "--json"});
  ASSERT_TRUE(exitedInTime(tf));
  ASSERT_EQ(tf.exitCode, 0) << tf.err;
  EXPECT_LT(norm(jsonVec(tf.out, "front") - (origin + 52.0 * dir)), 1.5) << tf.out;
}

TEST_F(CliPick, BadInputGivesOneErrorLineAndANonZeroExit) {
  const std::string d = (dir_ / "series").string();
  std::ofstream(dir_ / "bad.json") << R"({"scalar_opacity": [[0, 0], [10, 2]]})";
  std::ofstream(dir_ / "broken.json") << "{not json";
  const std::vector<std::string> cases[] = {
      {"pick", d},                                                                   // no --ray
      {"pick", d, "--ray", "0", "0", "0", "1", "0"},                                 // five numbers
      {"pick", d, "--ray", "0", "0", "x", "1", "0", "0"},                            // not a number
      {"pick", d, "--ray", "0", "0", "0", "0", "0", "0"},                            // zero direction
      {"pick", d, "--ray", "0", "0", "0", "1", "0", "0", "--method", "best"},        // unknown method
      {"pick", d, "--ray", "0", "0", "0", "1", "0", "0", "--preset", "ct-nope"},     // unknown preset
      {"pick", d, "--ray", "0", "0", "0", "1", "0", "0", "--position", "middle"},    // bad position
      {"pick", d, "--ray", "0", "0", "0", "1", "0", "0", "--sample-distance", "0"},  // bad step
      {"pick", d, "--ray", "0", "0", "0", "1", "0", "0", "--tf", (dir_ / "bad.json").string()},
      {"pick", d, "--ray", "0", "0", "0", "1", "0", "0", "--tf", (dir_ / "broken.json").string()},
      {"pick", d, "--ray", "0", "0", "0", "1", "0", "0", "--tf", (dir_ / "none.json").string()},
      {"pick", (dir_ / "nowhere").string(), "--ray", "0", "0", "0", "1", "0", "0"},  // no such folder
      {"pick", d, "--ray", "0", "0", "0", "1", "0", "0", "--frobnicate"},
      {"bench-pick", d, "--rays", "0"},
  };
  for (const std::vector<std::string>& args : cases) {
    const std::string shown = ::testing::PrintToString(args);
    const ProcessResult r = runCli(args);
    EXPECT_TRUE(exitedInTime(r)) << shown;
    EXPECT_NE(r.exitCode, 0) << shown;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << shown << " -> " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << shown << " -> " << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir_ / "series"));  // nothing written into the input folder
}
