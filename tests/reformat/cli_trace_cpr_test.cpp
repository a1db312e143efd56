// sightline-cli trace and cpr end to end: a helix tube written as a real DICOM series
// (oblique, anisotropic) by the phantom generator, loaded by io in the real executable,
// traced from a jittered stroke, saved as a Curve markup, reformatted into a NRRD that ITK
// reads back; and every kind of bad input refused with one error line and no output file.
#include <QByteArray>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkNrrdImageIO.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "markups/curve_markup.h"
#include "phantom/dicom_writer.h"
#include "tests/picking/trace_fixture.h"
#include "tests/support/cli_run.h"
#include "tube_volume.h"

namespace fs = std::filesystem;
using namespace reformat_test;
using testsupport::exitedInTime;
using testsupport::runCli;

namespace {

class TraceCprCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(SIGHTLINE_BINARY_DIR) / "tests" / ("trace_cpr_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    phantom::Phantom p;
    phantom::addTube(p, helixAxis(), kRadius, kLumen, "helix", 0, 1, 300);
    phantom::SeriesOptions o;
    o.voxelize.supersample = 2;
    o.voxelize.threads = 2;
    phantom::writeSeries(p, obliqueGrid(20, {0.7, 0.7, 1.2}, rotation({1, 1, 0}, 20)), o, (dir_ / "series").string());
    // The stroke along the helix's side view, and rays over empty space.
    writeRays("stroke.json", picking_test::strokeAlong(helixAxis(), {0, 1, 0.1}, 0.05, 0.95, 200));
    std::vector<picking::Ray> empty;
    for (int i = 0; i < 20; ++i) empty.push_back({{-30.0 + i, -100, 35}, {0, 1, 0}});
    writeRays("empty.json", empty);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static void writeRays(const char* name, const std::vector<picking::Ray>& rays) {
    QJsonArray a;
    for (const picking::Ray& r : rays) {
      QJsonObject o;
      o["origin"] = QJsonArray{r.originLps.x, r.originLps.y, r.originLps.z};
      o["direction"] = QJsonArray{r.direction.x, r.direction.y, r.direction.z};
      a.append(o);
    }
    QJsonObject root;
    root["rays"] = a;
    writeText(name, QJsonDocument(root).toJson());
  }
  static std::string writeText(const char* name, const QByteArray& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text.toStdString();
    return (dir_ / name).string();
  }
  static std::string at(const char* name) { return (dir_ / name).string(); }
  static std::string series() { return at("series"); }

  // Exit code != 0, exactly one stderr line starting "error: ", and no file at `out`.
  static void expectRefused(const std::vector<std::string>& args, const std::string& out, const char* mentions) {
    const testsupport::ProcessResult r = runCli(args);
    ASSERT_TRUE(exitedInTime(r));
    EXPECT_NE(r.exitCode, 0) << r.out;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
    if (!out.empty()) {
      EXPECT_FALSE(fs::exists(out)) << out;
    }
  }

  static fs::path dir_;
};
fs::path TraceCprCli::dir_;

picking::Vec3 vec(const QJsonValue& v) {
  const QJsonArray a = v.toArray();
  return {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
}

TEST_F(TraceCprCli, TracesTheHelixSavesItAndReadsItStraightened) {
  const testsupport::ProcessResult t = runCli(
      {"trace", series(), "--rays", at("stroke.json"), "--preset", "ct-angio", "--json", "--mrk", at("trace.mrk.json")});
  ASSERT_TRUE(exitedInTime(t));
  ASSERT_EQ(t.exitCode, 0) << t.summary();
  const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(t.out)).object();
  const QJsonArray points = o["points"].toArray(), curve = o["curve"].toArray();
  ASSERT_EQ(points.size(), 200);
  int onHelix = 0;
  for (const QJsonValue& p : points)
    if (p.isArray()) {
      ++onHelix;
      EXPECT_LE(phantom::distanceToCentreline(helixAxis(), vec(p)), kRadius + 0.6);  // inside the tube
    }
  EXPECT_GE(onHelix, 190);
  ASSERT_GE(curve.size(), 10);
  for (const QJsonValue& p : curve) EXPECT_LE(phantom::distanceToCentreline(helixAxis(), vec(p)), 1.2);  // a voxel
  EXPECT_EQ(o["status"].toString(), "tracing");

  // The markup holds the printed curve (LPS, as Slicer reads it).
  const markups::CurveMarkup m = markups::readCurveMarkup(at("trace.mrk.json"));
  ASSERT_EQ(m.pointsLps.size(), size_t(curve.size()));
  for (int i = 0; i < curve.size(); ++i) EXPECT_LT(core::norm(m.pointsLps[i] - vec(curve[i])), 1e-9);

  const testsupport::ProcessResult c = runCli({"cpr", series(), "--curve", at("trace.mrk.json"), "--out",
                                               at("cpr.nrrd"), "--width", "20", "--pixel", "0.25"});
  ASSERT_TRUE(exitedInTime(c));
  ASSERT_EQ(c.exitCode, 0) << c.summary();
  using ImageType = itk::Image<float, 2>;
  auto reader = itk::ImageFileReader<ImageType>::New();
  reader->SetImageIO(itk::NrrdImageIO::New());
  reader->SetFileName(at("cpr.nrrd"));
  reader->Update();
  const ImageType* img = reader->GetOutput();
  const int w = int(img->GetLargestPossibleRegion().GetSize()[0]), h = int(img->GetLargestPossibleRegion().GetSize()[1]);
  EXPECT_EQ(w, 81);
  EXPECT_DOUBLE_EQ(img->GetSpacing()[0], 0.25);
  EXPECT_DOUBLE_EQ(img->GetSpacing()[1], 0.25);
  // Its length: the helix's arc length between the curve's ends, within 2%.
  double t0 = 0, t1 = 0;
  phantom::distanceToCentreline(helixAxis(), m.pointsLps.front(), &t0);
  phantom::distanceToCentreline(helixAxis(), m.pointsLps.back(), &t1);
  const double truth = (t1 - t0) * helixAxis().lengthMm;
  EXPECT_NEAR((h - 1) * 0.25, truth, 0.02 * truth);
  // The lumen centred on the middle column with the tube's diameter, row by row.
  std::vector<float> row(w);
  int rows = 0;
  for (int y = 8; y < h - 8; ++y) {
    for (int x = 0; x < w; ++x) row[x] = img->GetPixel({{x, y}});
    double l = 0, r = 0;
    ASSERT_TRUE(rowLumen(row.data(), w, 0.5 * kLumen, l, r)) << "row " << y;
    EXPECT_LE(std::abs(0.5 * (l + r) - w / 2) * 0.25, 0.7) << "row " << y;  // a voxel
    EXPECT_NEAR((r - l) * 0.25, 2 * kRadius, 0.7) << "row " << y;  // across a curve within a voxel of the axis
    ++rows;
  }
  EXPECT_GT(rows, 100);
}

TEST_F(TraceCprCli, AStrokeOverNothingSaysSoAndWritesNoCurve) {
  const testsupport::ProcessResult t =
      runCli({"trace", series(), "--rays", at("empty.json"), "--preset", "ct-angio", "--json"});
  ASSERT_TRUE(exitedInTime(t));
  ASSERT_EQ(t.exitCode, 0) << t.summary();
  const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(t.out)).object();
  EXPECT_EQ(o["points"].toArray().size(), 20);
  for (const QJsonValue& p : o["points"].toArray()) EXPECT_TRUE(p.isNull());
  EXPECT_TRUE(o["curve"].toArray().isEmpty());
  EXPECT_EQ(o["status"].toString(), "nothing visible along the stroke");
  expectRefused({"trace", series(), "--rays", at("empty.json"), "--preset", "ct-angio", "--mrk", at("none.mrk.json")},
                at("none.mrk.json"), "nothing visible");
}

TEST_F(TraceCprCli, RefusesBadRaysFiles) {
  const std::string out = at("bad.mrk.json");
  auto trace = [&](const std::string& rays) {
    return std::vector<std::string>{"trace", series(), "--rays", rays, "--mrk", out};
  };
  expectRefused(trace(writeText("r1.json", "not json")), out, "invalid JSON");
  expectRefused(trace(writeText("r2.json", "{\"points\": []}")), out, "\"rays\" array");
  expectRefused(trace(writeText("r3.json", "{\"rays\": []}")), out, "no rays");
  expectRefused(trace(writeText("r4.json", "{\"rays\": [{\"origin\": [0,0,0], \"direction\": [0,0,0]}]}")), out,
                "zero direction");
  expectRefused(trace(writeText("r5.json", "{\"rays\": [{\"origin\": [0,0], \"direction\": [0,1,0]}]}")), out,
                "ray 1 needs");
  expectRefused(trace(at("absent.json")), out, "does not exist");
  expectRefused(trace(dir_.string()), out, "not a regular file");
  expectRefused({"trace", series(), "--rays", at("stroke.json"), "--preset", "ct-angio", "--tf", "x"}, out, "not both");
  expectRefused({"trace", series()}, out, "--rays");
}

TEST_F(TraceCprCli, RefusesBadCurvesAndOptions) {
  const std::string out = at("bad.nrrd");
  auto cpr = [&](const std::string& curve) {
    return std::vector<std::string>{"cpr", series(), "--curve", curve, "--out", out};
  };
  const QByteArray head = "{\"markups\": [{\"type\": \"Curve\", \"coordinateSystem\": \"";
  expectRefused(cpr(writeText("c1.mrk.json", head + "LPS\", \"controlPoints\": [{\"position\": [0,0,0]}]}]}")), out,
                "at least two points");
  expectRefused(cpr(writeText("c2.mrk.json", head + "IJK\", \"controlPoints\": []}]}")), out, "cannot be converted");
  expectRefused(cpr(writeText("c3.mrk.json", head + "LPS\", \"controlPoints\": [{\"position\": [0,NaN,0]}, "
                                                    "{\"position\": [0,0,1]}]}]}")),
                out, "invalid JSON");
  const std::string far = writeText("c4.mrk.json", head + "LPS\", \"controlPoints\": [{\"position\": [500,0,0]}, "
                                                         "{\"position\": [500,0,10]}]}]}");
  expectRefused(cpr(far), out, "outside the volume");
  const std::string good = writeText("c5.mrk.json", head + "LPS\", \"controlPoints\": [{\"position\": [0,0,-5]}, "
                                                          "{\"position\": [0,0,5]}]}]}");
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = cpr(good);
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  expectRefused(with({"--mode", "curved"}), out, "--mode");
  expectRefused(with({"--width", "0"}), out, "--width");
  expectRefused(with({"--pixel", "nan"}), out, "--pixel");
  expectRefused(with({"--rotation", "inf"}), out, "--rotation");
  expectRefused({"cpr", series(), "--curve", good}, out, "--out");
  expectRefused({"cpr", series(), "--curve", good, "--out", at("missing/x.nrrd")}, at("missing/x.nrrd"),
                "cannot write");
  // The good curve, for contrast, writes its image.
  const testsupport::ProcessResult ok = runCli(with({"--mode", "stretched", "--rotation", "30"}));
  ASSERT_TRUE(exitedInTime(ok));
  EXPECT_EQ(ok.exitCode, 0) << ok.summary();
  EXPECT_TRUE(fs::exists(out));
  fs::remove(out);
}

}  // namespace
