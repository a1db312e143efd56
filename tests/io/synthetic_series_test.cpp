// Synthetic series from the phantom DICOM writer, whose SeriesTruth is exact: the geometry
// as encoded and the stored values. Each geometry and encoding option must load to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/series.h"
#include "tests/io/data_paths.h"
#include "tests/io/nifti_reference.h"
#include "tests/io/phantom_series.h"
#include "phantom/dicom_writer.h"
#include "tests/support/syntax_names.h"

namespace {

using phantom::SeriesOptions;

// A volume whose value is linear in i, j and k, so linear interpolation along k is exact.
phantom::Voxels rampVolume(const core::Grid& grid) {
  phantom::Voxels v;
  v.grid = grid;
  v.type = core::VoxelType::Int16;
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i) v.int16Voxels.push_back(int16_t(-1000 + 3 * i + 40 * j + 100 * k));
  return v;
}

core::Grid axialGrid() {
  core::Grid g;
  g.dims = {24, 20, 12};
  g.spacingMm = {0.75, 0.8, 2.5};
  g.originLps = {-9.5, 12.25, -40};
  return g;
}

// A rotation about an oblique axis: no axis is aligned with a patient axis.
core::Grid obliqueGrid() {
  core::Grid g = axialGrid();
  const double a = 0.4, b = 0.3;
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  g.direction = {ca, -sa * cb, sa * sb, sa, ca * cb, -ca * sb, 0, sb, cb};
  return g;
}

using iotest::Loaded;
using iotest::truthCorners;

Loaded writeAndLoad(const std::string& name, const phantom::Voxels& voxels, const SeriesOptions& options) {
  return iotest::writeAndLoad("synthetic-" + name, voxels, options);
}

double valueAt(const io::Volume& v, size_t index) {
  return v.valueAt(int64_t(index));
}

void expectExact(const Loaded& l, double valueTolerance = 0) {
  const core::Grid& g = l.truth.grid;
  EXPECT_EQ(l.info.grid.dims, (std::array<int64_t, 3>{g.dims[0], g.dims[1], g.dims[2]}));
  EXPECT_LT(iotest::cornerSetDistance(iotest::cornersLps(l.info.grid), truthCorners(g)), 1e-6);
  // Not only the corner set: origin and axes in the same order as the writer's grid.
  EXPECT_NEAR(l.info.grid.originLps[0], g.originLps.x, 1e-9);
  EXPECT_NEAR(l.info.grid.originLps[2], g.originLps.z, 1e-9);
  for (int n = 0; n < 9; ++n) EXPECT_NEAR(l.info.grid.direction[size_t(n)], g.direction[size_t(n)], 1e-6) << n;
  ASSERT_EQ(l.volume->voxelCount(), g.voxelCount());
  int64_t wrong = 0;
  for (int64_t n = 0; n < g.voxelCount(); ++n)
    if (std::abs(valueAt(*l.volume, size_t(n)) - l.truth.rescaledValue(n)) > valueTolerance) ++wrong;
  EXPECT_EQ(wrong, 0) << "voxels differ from the written truth";
}

TEST(SyntheticSeries, AxialAscending) {
  const Loaded l = writeAndLoad("axial", rampVolume(axialGrid()), {});
  expectExact(l);
  EXPECT_EQ(l.volume->type, core::VoxelType::Int16);
  EXPECT_TRUE(l.info.warnings.empty());
}

TEST(SyntheticSeries, ObliqueReversedShuffledNamesNoExtension) {
  SeriesOptions o;
  o.instanceOrder = phantom::InstanceOrder::Reversed;
  o.fileNaming = phantom::FileNaming::Shuffled;
  o.fileExtension = "";
  expectExact(writeAndLoad("oblique", rampVolume(obliqueGrid()), o));
}

TEST(SyntheticSeries, ShuffledInstanceNumbersSortByPosition) {
  SeriesOptions o;
  o.instanceOrder = phantom::InstanceOrder::Shuffled;
  o.fileNaming = phantom::FileNaming::ByUid;
  expectExact(writeAndLoad("shuffled", rampVolume(axialGrid()), o));
}

TEST(SyntheticSeries, GantryTiltIsCarriedAsShear) {
  SeriesOptions o;
  o.gantryTiltDeg = 20;
  const Loaded l = writeAndLoad("tilt", rampVolume(phantom::withGantryTilt(axialGrid(), 20)), o);
  expectExact(l);
  bool warned = false;
  for (const auto& w : l.info.warnings) warned |= w.find("gantry tilt 20 degrees") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(SyntheticSeries, MissingSliceIsResampledOntoTheFullGrid) {
  SeriesOptions o;
  o.missingSlices = {5};
  const Loaded l = writeAndLoad("missing", rampVolume(axialGrid()), o);
  EXPECT_EQ(l.info.images, 11);
  // The ramp is linear in k, so the interpolated slice 5 equals what was not written.
  expectExact(l);
  ASSERT_FALSE(l.info.warnings.empty());
  EXPECT_NE(l.info.warnings[0].find("uneven slice spacing"), std::string::npos);
}

TEST(SyntheticSeries, IntegralRescaleStaysInt16) {
  SeriesOptions o;
  o.signedPixels = false;
  o.bitsStored = 12;
  o.rescaleIntercept = -1024;
  o.rescaleSlope = 1;
  const Loaded l = writeAndLoad("rescale-int", rampVolume(axialGrid()), o);
  EXPECT_EQ(l.volume->type, core::VoxelType::Int16);
  expectExact(l);
}

// Issue 13: the stored integers stay 16-bit, with one rescale per volume carrying the slope and
// intercept. Each layout below is checked against the writer's truth: the voxels are the stored
// values (moved by -32768 for unsigned 16-bit), the rescale the written one, the values
// stored * slope + intercept.
void expectStoredPlusRescale(const Loaded& l, int offset, double slope, double intercept) {
  ASSERT_EQ(l.volume->type, io::VoxelType::Int16);
  EXPECT_EQ(l.info.voxelType, io::VoxelType::Int16) << "the scan must say what the load gives";
  EXPECT_EQ(l.volume->rescale.slope, slope);
  EXPECT_DOUBLE_EQ(l.volume->rescale.intercept, intercept - offset * slope);
  EXPECT_TRUE(l.info.rescale == l.volume->rescale);
  int64_t wrongVoxels = 0, wrongValues = 0;
  for (int64_t n = 0; n < l.volume->voxelCount(); ++n) {
    if (l.volume->int16Voxels[size_t(n)] != l.truth.storedValues[size_t(n)] + offset) ++wrongVoxels;
    const double truth = l.truth.rescaledValue(n);
    if (std::abs(l.volume->valueAt(n) - truth) > 1e-9 * std::max(1.0, std::abs(truth))) ++wrongValues;
  }
  EXPECT_EQ(wrongVoxels, 0);
  EXPECT_EQ(wrongValues, 0);
}

phantom::Voxels valuesVolume(const core::Grid& grid, double slope, double intercept, int lo, int hi) {
  phantom::Voxels v;
  v.grid = grid;
  v.type = core::VoxelType::Float32;
  for (int64_t n = 0; n < grid.voxelCount(); ++n) v.floatVoxels.push_back(float(lo + n * 7919 % (hi - lo + 1)) * float(slope) + float(intercept));
  return v;
}

TEST(SyntheticSeries, GeStyleSignedWithInterceptKeepsTheStoredIntegers) {
  SeriesOptions o;
  o.signedPixels = true;
  o.bitsStored = 16;
  o.rescaleIntercept = -1024;
  const Loaded l = writeAndLoad("ge-signed", valuesVolume(axialGrid(), 1, -1024, -2000, 31000), o);
  expectStoredPlusRescale(l, 0, 1, -1024);
}

TEST(SyntheticSeries, PhilipsStyleTwelveBitFractionalSlopeKeepsTheStoredIntegers) {
  SeriesOptions o;
  o.modality = phantom::Modality::MR;
  o.signedPixels = false;
  o.bitsStored = 12;
  o.rescaleSlope = 2.36;
  const Loaded l = writeAndLoad("philips-12bit", valuesVolume(axialGrid(), 2.36, 0, 0, 4095), o);
  expectStoredPlusRescale(l, 0, 2.36, 0);
}

TEST(SyntheticSeries, UnsignedSixteenBitFullRangeStaysSixteenBit) {
  SeriesOptions o;
  o.modality = phantom::Modality::MR;
  o.signedPixels = false;
  o.bitsStored = 16;
  o.rescaleSlope = 0.5;
  o.rescaleIntercept = 10;
  const Loaded l = writeAndLoad("unsigned-16", valuesVolume(axialGrid(), 0.5, 10, 0, 65535), o);
  expectStoredPlusRescale(l, -32768, 0.5, 10);
  EXPECT_GT(*std::max_element(l.truth.storedValues.begin(), l.truth.storedValues.end()), 60000) << "beyond int16";
}

// Frames whose slopes differ share no rescale: float, with each frame's own values.
TEST(SyntheticSeries, FramesWithDifferentSlopesBecomeFloat) {
  const std::string dir = iotest::scratchFolder("synthetic-per-frame-slopes");
  core::Grid lower = axialGrid();
  lower.dims[2] = 6;
  core::Grid upper = lower;
  upper.originLps = lower.indexToLps(0, 0, 6);
  SeriesOptions o;
  o.signedPixels = false;
  o.bitsStored = 12;
  o.seriesUid = "1.2.826.0.1.3680043.2.1125.13.1";
  o.studyUid = "1.2.826.0.1.3680043.2.1125.13.2";
  o.frameOfReferenceUid = "1.2.826.0.1.3680043.2.1125.13.3";
  o.rescaleSlope = 0.7;
  o.filePrefix = "A";
  const phantom::SeriesTruth a = phantom::writeSeries(valuesVolume(lower, 0.7, 0, 0, 4095), o, dir);
  o.rescaleSlope = 1.3;
  o.filePrefix = "B";
  const phantom::SeriesTruth b = phantom::writeSeries(valuesVolume(upper, 1.3, 0, 0, 4095), o, dir);
  const auto series = io::scanFolder(dir);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].voxelType, io::VoxelType::Float32);
  const auto v = io::loadSeries(series[0]);
  ASSERT_EQ(v->type, io::VoxelType::Float32);
  EXPECT_TRUE(v->rescale == io::Rescale{});
  ASSERT_EQ(v->voxelCount(), 2 * lower.voxelCount());
  int64_t wrong = 0;
  for (int64_t n = 0; n < lower.voxelCount(); ++n) {
    wrong += std::abs(v->valueAt(n) - a.rescaledValue(n)) > 1e-3;
    wrong += std::abs(v->valueAt(lower.voxelCount() + n) - b.rescaledValue(n)) > 1e-3;
  }
  EXPECT_EQ(wrong, 0);
}

TEST(SyntheticSeries, Monochrome1KeepsValuesAndWarns) {
  SeriesOptions o;
  o.monochrome1 = true;
  const Loaded l = writeAndLoad("mono1", rampVolume(axialGrid()), o);
  expectExact(l);
  ASSERT_FALSE(l.info.warnings.empty());
  EXPECT_NE(l.info.warnings[0].find("MONOCHROME1"), std::string::npos);
}

class SyntheticSyntax : public testing::TestWithParam<phantom::TransferSyntax> {};

TEST_P(SyntheticSyntax, DecodesToTheStoredValues) {
  SeriesOptions o;
  o.transferSyntax = GetParam();
  expectExact(writeAndLoad(std::string("syntax-") + phantom::transferSyntaxUid(GetParam()), rampVolume(axialGrid()), o));
}

INSTANTIATE_TEST_SUITE_P(AllSyntaxes, SyntheticSyntax,
                         testing::Values(phantom::TransferSyntax::ExplicitLittleEndian,
                                         phantom::TransferSyntax::ImplicitLittleEndian,
                                         phantom::TransferSyntax::ExplicitBigEndian,
                                         phantom::TransferSyntax::RleLossless,
                                         phantom::TransferSyntax::JpegLossless,
                                         phantom::TransferSyntax::JpegLsLossless,
                                         phantom::TransferSyntax::Jpeg2000Lossless),
                         phantom::syntaxTestName);

TEST(SyntheticSeries, TwoSeriesInOneFolderAreListedApart) {
  const std::string dir = iotest::scratchFolder("two-series");
  SeriesOptions a, b;
  a.filePrefix = "A";
  b.filePrefix = "B";
  b.seriesDescription = "second";
  const auto ta = phantom::writeSeries(rampVolume(axialGrid()), a, dir);
  const auto tb = phantom::writeSeries(rampVolume(obliqueGrid()), b, dir);
  const auto series = io::scanFolder(dir);
  ASSERT_EQ(series.size(), 2u);
  for (const auto& s : series) {
    const bool isA = s.uid == ta.seriesUid;
    EXPECT_TRUE(isA || s.uid == tb.seriesUid);
    EXPECT_EQ(s.images, 12);
    EXPECT_LT(iotest::cornerSetDistance(iotest::cornersLps(s.grid), truthCorners(isA ? ta.grid : tb.grid)), 1e-6);
  }
}

TEST(SyntheticSeries, RepeatedPositionsLoadTheFirstVolume) {
  const std::string dir = iotest::scratchFolder("4d");
  SeriesOptions first, second;
  first.seriesUid = second.seriesUid = "1.2.826.0.1.3680043.2.1125.99.4";
  first.filePrefix = "T1-";
  second.filePrefix = "T2-";
  const phantom::Voxels v = rampVolume(axialGrid());
  phantom::Voxels later = v;
  for (auto& x : later.int16Voxels) x = int16_t(x + 7);
  const auto truth = phantom::writeSeries(v, first, dir);
  phantom::writeSeries(later, second, dir);
  const auto series = io::scanFolder(dir);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].images, 24);
  EXPECT_EQ(series[0].grid.dims[2], 12);
  bool warned = false;
  for (const auto& w : series[0].warnings) warned |= w.find("2 volumes (4D)") != std::string::npos;
  EXPECT_TRUE(warned);
  const auto vol = io::loadSeries(series[0]);
  for (int64_t n = 0; n < vol->voxelCount(); n += 97) EXPECT_EQ(vol->valueAt(n), truth.rescaledValue(n));
}

TEST(SyntheticSeries, ProgressRisesToOneAndCancelStops) {
  const std::string dir = iotest::scratchFolder("progress");
  phantom::writeSeries(rampVolume(axialGrid()), {}, dir);
  std::vector<double> seen;
  const auto series = io::scanFolder(dir, [&](double f) { seen.push_back(f); return true; });
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_THROW(io::loadSeries(series.at(0), [](double) { return false; }), io::Cancelled);
  EXPECT_THROW(io::scanFolder(dir, [](double) { return false; }), io::Cancelled);
}

TEST(SyntheticSeries, HandBuiltSeriesInfoReReadsHeaders) {
  const std::string dir = iotest::scratchFolder("hand-built");
  const auto truth = phantom::writeSeries(rampVolume(obliqueGrid()), {}, dir);
  io::SeriesInfo info;
  info.uid = truth.seriesUid;
  for (const auto& f : truth.files) info.files.push_back(f.path);
  const auto v = io::loadSeries(info);
  EXPECT_LT(iotest::cornerSetDistance(iotest::cornersLps(v->grid), truthCorners(truth.grid)), 1e-6);
  EXPECT_EQ(v->valueAt(5), truth.rescaledValue(5));
}

}  // namespace
