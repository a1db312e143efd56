// `sightline-cli info` end to end: JSON keys and values for a phantom series with known
// geometry, and one `error:` line with a non-zero exit for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <fstream>
#include <string>
#include <vector>

#include "tests/io/data_paths.h"
#include "phantom/dicom_writer.h"
#include "tests/support/cli_run.h"

namespace {

using testsupport::exitedInTime;
using testsupport::ProcessResult;

// `sightline-cli info` followed by `args`.
ProcessResult runInfo(std::vector<std::string> args) {
  args.insert(args.begin(), "info");
  return testsupport::runCli(args);
}

TEST(CliInfo, JsonDescribesTheSeries) {
  const std::string dir = iotest::scratchFolder("cli-info");
  phantom::Voxels v;
  v.grid.dims = {10, 8, 5};
  v.grid.spacingMm = {0.5, 0.625, 2};
  v.grid.originLps = {-10, 20, 30};
  for (int n = 0; n < 400; ++n) v.int16Voxels.push_back(int16_t(n - 100));
  phantom::SeriesOptions o;
  o.seriesDescription = "cli check";
  const auto truth = phantom::writeSeries(v, o, dir);
  const ProcessResult r = runInfo({dir, "--json", "--stats"});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
  const QJsonArray series = root["series"].toArray();
  ASSERT_EQ(series.size(), 1);
  const QJsonObject s = series[0].toObject();
  EXPECT_EQ(s["uid"].toString().toStdString(), truth.seriesUid);
  EXPECT_EQ(s["description"].toString(), "cli check");
  EXPECT_EQ(s["modality"].toString(), "CT");
  EXPECT_EQ(s["images"].toInt(), 5);
  EXPECT_EQ(s["dimensions"].toArray(), (QJsonArray{10, 8, 5}));
  EXPECT_EQ(s["spacing"].toArray(), (QJsonArray{0.5, 0.625, 2}));
  EXPECT_EQ(s["origin"].toArray(), (QJsonArray{-10, 20, 30}));
  EXPECT_EQ(s["direction"].toArray(), (QJsonArray{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  EXPECT_TRUE(s["warnings"].isArray());
  const QJsonObject stats = s["stats"].toObject();
  EXPECT_EQ(stats["min"].toDouble(), -100);
  EXPECT_EQ(stats["max"].toDouble(), 299);
  EXPECT_DOUBLE_EQ(stats["mean"].toDouble(), 99.5);
  EXPECT_EQ(s["voxel_type"].toString(), "int16");
  EXPECT_EQ(s["rescale"].toObject(), (QJsonObject{{"slope", 1}, {"intercept", 0}}));
}

// Philips-style MR: 12-bit unsigned with a fractional slope. The voxels stay the stored
// integers; info says so, and its statistics are those of the values, computed here from the
// written truth (stored * slope + intercept) independently of io.
TEST(CliInfo, FractionalSlopeIsReportedAndStatsAreOfTheValues) {
  const std::string dir = iotest::scratchFolder("cli-info-slope");
  phantom::Voxels v;
  v.grid.dims = {12, 10, 4};
  v.type = core::VoxelType::Float32;
  for (int n = 0; n < 480; ++n) v.floatVoxels.push_back(float((n * 37 % 4096) * 2.36 + 5.5));
  phantom::SeriesOptions o;
  o.modality = phantom::Modality::MR;
  o.signedPixels = false;
  o.bitsStored = 12;
  o.rescaleSlope = 2.36;
  o.rescaleIntercept = 5.5;
  const auto truth = phantom::writeSeries(v, o, dir);
  const ProcessResult r = runInfo({dir, "--json", "--stats"});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonObject s = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object()["series"].toArray()[0].toObject();
  EXPECT_EQ(s["voxel_type"].toString(), "int16");
  EXPECT_EQ(s["rescale"].toObject()["slope"].toDouble(), 2.36);
  EXPECT_EQ(s["rescale"].toObject()["intercept"].toDouble(), 5.5);
  double lo = 1e300, hi = -1e300, sum = 0;
  for (int64_t n = 0; n < 480; ++n) {
    lo = std::min(lo, truth.rescaledValue(n));
    hi = std::max(hi, truth.rescaledValue(n));
    sum += truth.rescaledValue(n);
  }
  const QJsonObject stats = s["stats"].toObject();
  EXPECT_NEAR(stats["min"].toDouble(), lo, 1e-6 * std::abs(lo) + 1e-9);
  EXPECT_NEAR(stats["max"].toDouble(), hi, 1e-6 * std::abs(hi));
  EXPECT_NEAR(stats["mean"].toDouble(), sum / 480, 1e-6 * std::abs(sum / 480));
}

TEST(CliInfo, BadInputIsOneErrorLine) {
  const ProcessResult missing = runInfo({"/nonexistent/folder"});
  EXPECT_TRUE(exitedInTime(missing));
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_EQ(missing.err, "error: no such file or folder: '/nonexistent/folder'\n");
  const std::string dir = iotest::scratchFolder("cli-info-text");
  std::ofstream(dir + "/readme.txt") << "hello";
  const ProcessResult notDicom = runInfo({dir});
  EXPECT_TRUE(exitedInTime(notDicom));
  EXPECT_NE(notDicom.exitCode, 0);
  EXPECT_EQ(notDicom.err, "error: no DICOM files in '" + dir + "'\n");
}

}  // namespace

// Header strings are untrusted: an ESC or BEL byte in a header (here the series
// description, written by the phantom writer as a corrupt file would carry it) reaches the
// terminal escaped in the text form, and unchanged, as valid JSON, in the JSON form.
TEST(CliInfo, ControlCharactersInHeadersAreEscaped) {
  const std::string dir = iotest::scratchFolder("cli-info-escape");
  phantom::Voxels v;
  v.grid.dims = {4, 4, 2};
  v.int16Voxels.assign(32, 0);
  phantom::SeriesOptions o;
  const std::string hostile = "evil\x1b]0;owned\x07\x1b[2J";
  o.seriesDescription = hostile;
  phantom::writeSeries(v, o, dir);
  ProcessResult r = runInfo({dir});
  ASSERT_TRUE(exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << "an ESC byte reached the terminal";
  EXPECT_EQ(r.out.find('\x07'), std::string::npos) << "a BEL byte reached the terminal";
  EXPECT_NE(r.out.find("evil\\x1b]0;owned\\x07\\x1b[2J"), std::string::npos) << r.out;

  r = runInfo({dir, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  QJsonParseError err{};
  const auto doc = QJsonDocument::fromJson(QByteArray::fromStdString(r.out), &err);
  ASSERT_EQ(err.error, QJsonParseError::NoError) << r.out;
  EXPECT_EQ(doc.object()["series"].toArray()[0].toObject()["description"].toString().toStdString(), hostile);
}
