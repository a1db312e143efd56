// `sightline-cli reslice` end to end on a DICOM phantom: the NRRD read back by ITK has the
// plane's geometry (derived here from the flags alone), HU values that match the tests'
// own trilinear sampling, slabs, the documented defaults; bad input is one `error:` line,
// a non-zero exit and no output file, and nothing is written into the input folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tests/io/data_paths.h"
#include "tests/render/nrrd_read_back.h"
#include "tests/render/reslice_phantoms.h"
#include "tests/render/trilinear_reference.h"
#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;
using core::Vec3;
using testsupport::exitedInTime;

struct Fixture {
  rendertest::PhantomSeries series;
  rendertest::TrilinearField truth;
  double range = 1;
  std::string outDir;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.series = rendertest::writeAndLoadPhantom(rendertest::GridKind::Oblique, "cli-reslice-input");
    x.truth = rendertest::fieldOf(*x.series.volume);
    x.range = x.truth.maxValue() - x.truth.minValue();
    x.outDir = iotest::scratchFolder("cli-reslice-output");
    return x;
  }();
  return f;
}

testsupport::ProcessResult reslice(std::vector<std::string> args) {
  args.insert(args.begin(), {"reslice", fixture().series.dir});
  return testsupport::runCli(args);
}

void expectNear(const Vec3& a, const Vec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(CliReslice, WritesThePlaneInLpsWithHuValues) {
  const Fixture& f = fixture();
  const std::string out = f.outDir + "/plane.nrrd";
  const auto r = reslice({"--point", "2", "-3", "1", "--normal", "0.3", "-0.5", "0.8", "--up", "0", "0.2", "1",
                          "--size", "120", "100", "--pixel", "0.7", "--out", out});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const rendertest::ReadBack nrrd = rendertest::readNrrd(out);
  ASSERT_EQ(nrrd.volume->grid.dims, (std::array<int64_t, 3>{120, 100, 1}));

  // The plane from the flags: n = normal, up' = up's projection, right = n x up'.
  const Vec3 point{2, -3, 1}, n = normalized(Vec3{0.3, -0.5, 0.8}), up{0, 0.2, 1};
  const Vec3 upOnPlane = normalized(up - dot(up, n) * n), right = cross(n, upOnPlane);
  expectNear(nrrd.axis(0), 0.7 * right, 1e-9);
  expectNear(nrrd.axis(1), -0.7 * upOnPlane, 1e-9);  // rows run downwards
  expectNear(normalized(nrrd.axis(2)), n, 1e-9);
  // The point is the image's centre, on the plane; the axes are perpendicular to the normal.
  expectNear(nrrd.pixelLps(0, 0) + 59.5 * nrrd.axis(0) + 49.5 * nrrd.axis(1), point, 0.01);
  EXPECT_NEAR(dot(nrrd.pixelLps(0, 0) - point, n), 0, 0.01);
  EXPECT_NEAR(dot(nrrd.axis(0), n), 0, 1e-9);
  EXPECT_NEAR(dot(nrrd.axis(1), n), 0, 1e-9);
  EXPECT_GT(dot(nrrd.pixelLps(0, 0) - nrrd.pixelLps(0, 99), up), 0);  // up is up

  // Values: HU (the phantom's -1000..900, not the stored 48..3848) at every pixel inside.
  std::vector<double> errors;
  double lowest = 1e300, highest = -1e300;
  for (int row = 0; row < 100; ++row)
    for (int col = 0; col < 120; ++col) {
      const auto truth = f.truth.at(nrrd.pixelLps(col, row));
      if (!truth) continue;
      errors.push_back(std::abs(nrrd.at(col, row) - *truth));
      lowest = std::min<double>(lowest, nrrd.at(col, row));
      highest = std::max<double>(highest, nrrd.at(col, row));
    }
  ASSERT_GT(errors.size(), size_t{3000});
  EXPECT_LE(rendertest::quantile(errors, 0.99), 0.01 * f.range);
  EXPECT_LT(lowest, -900);
  EXPECT_GT(highest, 250);
}

TEST(CliReslice, WritesASlabAlongTheNormal) {
  const Fixture& f = fixture();
  const std::string out = f.outDir + "/mip.nrrd";
  const auto r = reslice({"--point", "0", "2", "0", "--normal", "-0.4", "0.2", "0.9", "--size", "90", "90", "--pixel",
                          "0.8", "--slab", "8", "--slab-mode", "mip", "--out", out});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const rendertest::ReadBack nrrd = rendertest::readNrrd(out);
  const Vec3 n = normalized(Vec3{-0.4, 0.2, 0.9});
  expectNear(nrrd.axis(2), 8.0 * n, 1e-9);  // the third axis spans the slab
  std::vector<double> errors;
  for (int row = 0; row < 90; ++row)
    for (int col = 0; col < 90; ++col) {
      const auto truth = rendertest::slabAlongNormal(f.truth, nrrd.pixelLps(col, row), n, 8, 0.12, render::SlabMode::Mip);
      if (truth) errors.push_back(std::abs(nrrd.at(col, row) - *truth));
    }
  ASSERT_GT(errors.size(), size_t{2000});
  EXPECT_LE(rendertest::quantile(errors, 0.99), 0.02 * f.range);
}

TEST(CliReslice, DefaultsAreTheIssuesOnes) {
  const Fixture& f = fixture();
  const std::string out = f.outDir + "/defaults.nrrd";
  // A coronal-like normal: superior is up; 256 x 256 pixels of the smallest spacing (1.2 mm).
  const auto r = reslice({"--point", "0", "0", "0", "--normal", "0.2", "1", "0.3", "--out", out});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const rendertest::ReadBack nrrd = rendertest::readNrrd(out);
  EXPECT_EQ(nrrd.volume->grid.dims, (std::array<int64_t, 3>{256, 256, 1}));
  EXPECT_NEAR(norm(nrrd.axis(0)), 1.2, 1e-9);
  EXPECT_NEAR(norm(nrrd.axis(1)), 1.2, 1e-9);
  const Vec3 n = normalized(Vec3{0.2, 1, 0.3}), s{0, 0, 1};
  expectNear(-1.0 * normalized(nrrd.axis(1)), normalized(s - dot(s, n) * n), 1e-9);
}

TEST(CliReslice, BadInputIsOneErrorLineAndNoFile) {
  const Fixture& f = fixture();
  const std::string out = f.outDir + "/bad.nrrd";
  const std::vector<std::vector<std::string>> cases = {
      {"--point", "0", "0", "0", "--normal", "0", "0", "0"},                        // zero normal
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--up", "0", "0", "0"},  // zero up
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--up", "0", "0", "-2"},  // parallel up
      {"--point", "900", "0", "0", "--normal", "0", "0", "1"},                      // far outside
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--slab", "5000"},       // absurd slab
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--slab", "-2"},
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--slab-mode", "mip"},   // mode, no slab
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--slab", "4", "--slab-mode", "max"},
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--size", "0", "10"},
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--size", "100000", "10"},
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--pixel", "0"},
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--pixel", "1e5"},
      {"--point", "0", "0", "--normal", "0", "0", "1"},                             // two numbers
      {"--point", "0", "0", "0", "--normal", "nan", "0", "1"},
      {"--normal", "0", "0", "1"},                                                  // no point
      {"--point", "0", "0", "0", "--normal", "0", "0", "1", "--series", "1.2.3"},   // no such series
  };
  for (std::vector<std::string> args : cases) {
    args.insert(args.end(), {"--out", out});
    const auto r = reslice(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    ASSERT_TRUE(exitedInTime(r)) << joined;
    EXPECT_NE(r.exitCode, 0) << joined;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << joined << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << joined;
  }
  // --out must be a .nrrd file; an input that is not a series is an error too.
  const auto wrongName = reslice({"--point", "0", "0", "0", "--normal", "0", "0", "1", "--out", f.outDir + "/x.png"});
  EXPECT_NE(wrongName.exitCode, 0);
  EXPECT_FALSE(fs::exists(f.outDir + "/x.png"));
  const auto empty = testsupport::runCli({"reslice", iotest::scratchFolder("cli-reslice-empty"), "--point", "0", "0", "0",
                                          "--normal", "0", "0", "1", "--out", out});
  EXPECT_NE(empty.exitCode, 0);
  EXPECT_EQ(empty.err.rfind("error: ", 0), 0u) << empty.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliReslice, NeverWritesIntoTheInputFolder) {
  const Fixture& f = fixture();
  auto listing = [&] {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(f.series.dir)) names.push_back(e.path().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  const auto before = listing();
  fs::create_directories(f.series.dir + "/sub");
  for (const std::string& target : {f.series.dir + "/plane.nrrd", f.series.dir + "/sub/plane.nrrd"}) {
    const auto r = reslice({"--point", "0", "0", "0", "--normal", "0", "0", "1", "--out", target});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(target));
  }
  fs::remove(f.series.dir + "/sub");
  EXPECT_EQ(listing(), before);
}

}  // namespace
