// Round trip: write series with every option, read them back with GDCM directly and check
// values and geometry to the last digit against the writer's ground truth, and the ground
// truth against the phantom it came from.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstring>
#include <set>

#include <gdcmReader.h>

#include "core/dicom_tags.h"
#include "tests/support/syntax_names.h"
#include "phantom/anatomy.h"
#include "phantom/decimal_string.h"
#include "phantom/dicom_writer.h"
#include "tests/phantom/dicom_read_back.h"

namespace phantom {
namespace {

namespace fs = std::filesystem;
using test::ReadSlice;
using test::readSlice;

constexpr double kPi = 3.14159265358979323846;

class DicomWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "-" + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::temp_directory_path() / ("sightline-phantom-" + std::to_string(getpid()) + "-" + name);
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir() const { return dir_.string(); }

  fs::path dir_;
};

// A small axial grid across the demo body: 40 x 30 x 7 voxels of 9 x 8.5 x 12 mm.
core::Grid smallGrid() {
  core::Grid g;
  g.dims = {40, 30, 7};
  g.spacingMm = {9, 8.5, 12};
  g.originLps = {-175.5, -123.25, -30};
  return g;
}

Voxels smallVolume(const core::Grid& g = smallGrid()) {
  VoxelizeOptions o;
  o.type = core::VoxelType::Float32;
  return voxelize(demoAnatomy(), g, o);
}

Vec3 column(const Mat3& m, int c) { return {m[c], m[3 + c], m[6 + c]}; }

// Everything a loader reads from the files must equal the truth exactly.
void expectFilesMatchTruth(const SeriesTruth& truth, const SeriesOptions& o) {
  ASSERT_FALSE(truth.files.empty());
  const core::Grid& g = truth.grid;
  const int64_t sliceSize = int64_t{g.dims[0]} * g.dims[1];
  for (const WrittenFile& f : truth.files) {
    SCOPED_TRACE(f.path);
    ASSERT_TRUE(fs::exists(f.path));
    const ReadSlice s = readSlice(f.path);
    EXPECT_EQ(s.transferSyntaxUid, truth.transferSyntaxUid);
    EXPECT_EQ(s.text(core::tag::SOPClassUID), truth.sopClassUid);
    EXPECT_EQ(s.text(core::tag::SOPInstanceUID), f.sopInstanceUid);
    EXPECT_EQ(s.text(core::tag::StudyInstanceUID), truth.studyUid);
    EXPECT_EQ(s.text(core::tag::SeriesInstanceUID), truth.seriesUid);
    EXPECT_EQ(s.text(core::tag::FrameOfReferenceUID), truth.frameOfReferenceUid);
    EXPECT_EQ(s.text(core::tag::Modality), o.modality == Modality::CT ? "CT" : "MR");
    EXPECT_EQ(s.text(core::tag::SeriesDescription), o.seriesDescription);
    EXPECT_EQ(std::stoi(s.text(core::tag::InstanceNumber)), f.instanceNumber);
    EXPECT_EQ(s.columns, g.dims[0]);
    EXPECT_EQ(s.rows, g.dims[1]);
    EXPECT_EQ(s.bitsAllocated, 16);
    EXPECT_EQ(s.bitsStored, o.bitsStored);
    EXPECT_EQ(s.highBit, o.bitsStored - 1);
    EXPECT_EQ(s.pixelRepresentation, o.signedPixels ? 1 : 0);
    EXPECT_EQ(s.text(core::tag::PhotometricInterpretation), o.monochrome1 ? "MONOCHROME1" : "MONOCHROME2");

    const std::vector<double> position = s.decimals(core::tag::ImagePositionPatient);
    ASSERT_EQ(position.size(), 3u);
    const Vec3 expected = truth.slicePositionsLps[f.sliceIndex];
    EXPECT_EQ(position[0], expected.x);
    EXPECT_EQ(position[1], expected.y);
    EXPECT_EQ(position[2], expected.z);
    const std::vector<double> iop = s.decimals(core::tag::ImageOrientationPatient);
    ASSERT_EQ(iop.size(), 6u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(iop[i], g.direction[3 * i]);
      EXPECT_EQ(iop[3 + i], g.direction[3 * i + 1]);
    }
    const std::vector<double> pixelSpacing = s.decimals(core::tag::PixelSpacing);
    ASSERT_EQ(pixelSpacing.size(), 2u);
    EXPECT_EQ(pixelSpacing[0], g.spacingMm.y);
    EXPECT_EQ(pixelSpacing[1], g.spacingMm.x);
    const std::vector<double> slope = s.decimals(core::tag::RescaleSlope), intercept = s.decimals(core::tag::RescaleIntercept);
    if (o.modality == Modality::CT || truth.rescaleSlope != 1 || truth.rescaleIntercept != 0) {
      ASSERT_EQ(slope.size(), 1u);
      ASSERT_EQ(intercept.size(), 1u);
      EXPECT_EQ(slope[0], truth.rescaleSlope);
      EXPECT_EQ(intercept[0], truth.rescaleIntercept);
    }

    ASSERT_EQ(static_cast<int64_t>(s.storedValues.size()), sliceSize);
    const int32_t* expectedValues = truth.storedValues.data() + sliceSize * f.sliceIndex;
    for (int64_t n = 0; n < sliceSize; ++n)
      ASSERT_EQ(s.storedValues[n], expectedValues[n]) << "pixel " << n;
  }
}

// The truth's rescaled values are the input voxels, quantised to the stored step.
void expectTruthMatchesVoxels(const SeriesTruth& truth, const Voxels& v) {
  ASSERT_EQ(truth.storedValues.size(), static_cast<size_t>(v.grid.voxelCount()));
  for (int k = 0; k < v.grid.dims[2]; ++k)
    for (int j = 0; j < v.grid.dims[1]; ++j)
      for (int i = 0; i < v.grid.dims[0]; ++i) {
        const int64_t n = i + int64_t{v.grid.dims[0]} * (j + int64_t{v.grid.dims[1]} * k);
        ASSERT_LE(std::abs(truth.rescaledValue(n) - v.at(i, j, k)), 0.5 * std::abs(truth.rescaleSlope))
            << i << " " << j << " " << k;
      }
}

TEST_F(DicomWriterTest, DefaultCtSeriesRoundTripsExactly) {
  const Voxels v = smallVolume();
  SeriesOptions o;
  const SeriesTruth truth = writeSeries(v, o, dir());
  ASSERT_EQ(truth.files.size(), 7u);
  EXPECT_EQ(truth.transferSyntaxUid, "1.2.840.10008.1.2.1");
  EXPECT_EQ(truth.sopClassUid, "1.2.840.10008.5.1.4.1.1.2");
  expectFilesMatchTruth(truth, o);
  expectTruthMatchesVoxels(truth, v);
  // These values encode exactly, so the truth is the grid itself.
  const core::Grid g = smallGrid();
  EXPECT_EQ(truth.grid.originLps.x, g.originLps.x);
  EXPECT_EQ(truth.grid.originLps.y, g.originLps.y);
  EXPECT_EQ(truth.grid.originLps.z, g.originLps.z);
  EXPECT_EQ(truth.grid.spacingMm.x, 9);
  EXPECT_EQ(truth.grid.spacingMm.y, 8.5);
  EXPECT_EQ(truth.grid.spacingMm.z, 12);
  EXPECT_EQ(truth.grid.direction, core::kIdentity3);
  const ReadSlice first = readSlice(truth.files.front().path);
  EXPECT_EQ(first.text(core::tag::PatientName), "Phantom^Sightline");
  EXPECT_EQ(first.decimals(core::tag::SliceThickness), std::vector<double>{12});
  EXPECT_EQ(first.text(core::tag::RescaleType), "HU");
  EXPECT_EQ(fs::path(truth.files.front().path).filename(), "IM0001.dcm");
}

class TransferSyntaxTest : public DicomWriterTest,
                           public ::testing::WithParamInterface<TransferSyntax> {};

TEST_P(TransferSyntaxTest, DecodesToTheSameStoredValues) {
  const Voxels v = smallVolume();
  SeriesOptions o;
  o.transferSyntax = GetParam();
  const SeriesTruth truth = writeSeries(v, o, dir());
  EXPECT_EQ(truth.transferSyntaxUid, transferSyntaxUid(GetParam()));
  expectFilesMatchTruth(truth, o);
  expectTruthMatchesVoxels(truth, v);
}

INSTANTIATE_TEST_SUITE_P(AllSyntaxes, TransferSyntaxTest,
                         ::testing::Values(TransferSyntax::ExplicitLittleEndian,
                                           TransferSyntax::ImplicitLittleEndian,
                                           TransferSyntax::ExplicitBigEndian,
                                           TransferSyntax::RleLossless, TransferSyntax::JpegLossless,
                                           TransferSyntax::JpegLsLossless,
                                           TransferSyntax::Jpeg2000Lossless),
                         phantom::syntaxTestName);

struct PixelCase {
  bool signedPixels;
  int bitsStored;
  double slope, intercept;
  TransferSyntax syntax;
};

void PrintTo(const PixelCase& c, std::ostream* os) {
  *os << (c.signedPixels ? "signed " : "unsigned ") << c.bitsStored << " bits, slope " << c.slope << ", intercept "
      << c.intercept << ", " << phantom::syntaxName(c.syntax);
}

class PixelEncodingTest : public DicomWriterTest, public ::testing::WithParamInterface<PixelCase> {};

TEST_P(PixelEncodingTest, StoredValuesAndRescaleRoundTrip) {
  const PixelCase c = GetParam();
  const Voxels v = smallVolume();
  SeriesOptions o;
  o.signedPixels = c.signedPixels;
  o.bitsStored = c.bitsStored;
  o.rescaleSlope = c.slope;
  o.rescaleIntercept = c.intercept;
  o.transferSyntax = c.syntax;
  const SeriesTruth truth = writeSeries(v, o, dir());
  expectFilesMatchTruth(truth, o);
  expectTruthMatchesVoxels(truth, v);
  const auto [lo, hi] = std::minmax_element(truth.storedValues.begin(), truth.storedValues.end());
  EXPECT_GE(*lo, c.signedPixels ? -(1 << (c.bitsStored - 1)) : 0);
  EXPECT_LT(*hi, c.signedPixels ? 1 << (c.bitsStored - 1) : 1 << c.bitsStored);
}

INSTANTIATE_TEST_SUITE_P(
    Encodings, PixelEncodingTest,
    ::testing::Values(PixelCase{false, 16, 1, -1024, TransferSyntax::ExplicitLittleEndian},
                      PixelCase{false, 12, 1, -1024, TransferSyntax::ExplicitLittleEndian},
                      PixelCase{true, 12, 1, 0, TransferSyntax::ExplicitLittleEndian},
                      PixelCase{true, 16, 0.5, -1000.25, TransferSyntax::ImplicitLittleEndian},
                      PixelCase{false, 12, 1, -1024, TransferSyntax::JpegLossless},
                      PixelCase{true, 12, 1, 0, TransferSyntax::RleLossless},
                      PixelCase{false, 12, 1, -1024, TransferSyntax::JpegLsLossless},
                      PixelCase{true, 16, 2.5, 0, TransferSyntax::Jpeg2000Lossless}),
    [](const ::testing::TestParamInfo<PixelCase>& info) {  // e.g. Signed12BitRleLossless
      const PixelCase& c = info.param;
      return std::string(c.signedPixels ? "Signed" : "Unsigned") + std::to_string(c.bitsStored) + "Bit" +
             phantom::syntaxName(c.syntax);
    });

TEST_F(DicomWriterTest, ObliqueOrientationIsEncodedAndSampledThere) {
  // Rotation with exactly encodable cosines (3-4-5 triangles), so truth == grid.
  core::Grid g = smallGrid();
  g.direction = {0.6, 0, 0.8, 0.8, 0, -0.6, 0, 1, 0};  // columns: (0.6,0.8,0) (0,0,1) (0.8,-0.6,0)
  g.originLps = {-120, -90, -100};
  const Voxels v = smallVolume(g);
  SeriesOptions o;
  const SeriesTruth truth = writeSeries(v, o, dir());
  expectFilesMatchTruth(truth, o);
  // i and j are the written cosines; k comes from positions rounded to DS digits.
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(truth.grid.direction[3 * r], g.direction[3 * r]);
    EXPECT_EQ(truth.grid.direction[3 * r + 1], g.direction[3 * r + 1]);
    EXPECT_NEAR(truth.grid.direction[3 * r + 2], g.direction[3 * r + 2], 1e-15);
  }
  EXPECT_NEAR(truth.grid.spacingMm.z, 12, 1e-13);
  // Every stored value is the anatomy at that voxel's LPS position.
  const Phantom p = demoAnatomy();
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; j += 3)
      for (int i = 0; i < g.dims[0]; i += 3)
        ASSERT_EQ(truth.rescaledValue(i + g.dims[0] * (j + int64_t{g.dims[1]} * k)),
                  p.valueAt(truth.grid.indexToLps(i, j, k)));
}

TEST_F(DicomWriterTest, NonExactValuesReportTheEncodedGeometry) {
  core::Grid g = smallGrid();
  g.spacingMm = {1.0 / 3.0, 0.7, 2.0 / 3.0};
  g.originLps = {kPi, -std::exp(1.0), 1e-7};
  g.direction = frameRotated({}, 2, 10).axes;
  g.dims = {8, 6, 4};
  const SeriesTruth truth = writeSeries(smallVolume(g), SeriesOptions{}, dir());
  expectFilesMatchTruth(truth, SeriesOptions{});
  EXPECT_EQ(truth.grid.spacingMm.x, encodedDecimal(1.0 / 3.0));
  EXPECT_NE(truth.grid.spacingMm.x, 1.0 / 3.0);
  EXPECT_NEAR(truth.grid.spacingMm.z, 2.0 / 3.0, 1e-13);
  EXPECT_EQ(truth.grid.originLps.x, encodedDecimal(kPi));
  const ReadSlice s = readSlice(truth.files[0].path);
  for (const auto& [tag, value] : s.attributes)
    if (tag == 0x00200032u || tag == 0x00200037u || tag == 0x00280030u) {
      size_t start = 0;
      for (size_t end = value.find('\\'); ; end = value.find('\\', start)) {
        const size_t len = (end == std::string::npos ? value.size() : end) - start;
        EXPECT_LE(len, 16u) << value;  // DS values have at most 16 characters
        if (end == std::string::npos) break;
        start = end + 1;
      }
    }
}

TEST_F(DicomWriterTest, GantryTiltShearsTheStackAsScannersWriteIt) {
  const double tiltDeg = 18.5;
  const core::Grid g = withGantryTilt(smallGrid(), tiltDeg);
  SeriesOptions o;
  o.gantryTiltDeg = tiltDeg;
  const Voxels v = smallVolume(g);
  const SeriesTruth truth = writeSeries(v, o, dir());
  expectFilesMatchTruth(truth, o);
  const ReadSlice s = readSlice(truth.files[0].path);
  EXPECT_EQ(s.decimals(core::tag::GantryDetectorTilt), std::vector<double>{18.5});
  const std::vector<double> iop = s.decimals(core::tag::ImageOrientationPatient);
  EXPECT_EQ(iop[4], encodedDecimal(std::cos(tiltDeg * kPi / 180)));
  EXPECT_EQ(iop[5], encodedDecimal(-std::sin(tiltDeg * kPi / 180)));
  // Positions step along the table (z) only; the slice normal is tilted away from it.
  for (int k = 1; k < g.dims[2]; ++k) {
    EXPECT_EQ(truth.slicePositionsLps[k].x, truth.slicePositionsLps[0].x);
    EXPECT_EQ(truth.slicePositionsLps[k].y, truth.slicePositionsLps[0].y);
    EXPECT_EQ(truth.slicePositionsLps[k].z, truth.slicePositionsLps[0].z + 12 * k);
  }
  EXPECT_EQ(column(truth.grid.direction, 2).z, 1);
  const Vec3 normal = cross(column(truth.grid.direction, 0), column(truth.grid.direction, 1));
  EXPECT_NEAR(std::acos(dot(normalized(normal), {0, 0, 1})) * 180 / kPi, tiltDeg, 1e-6);
  // Slice thickness is the distance between planes, not the table step.
  EXPECT_NEAR(s.decimals(core::tag::SliceThickness)[0], 12 * std::cos(tiltDeg * kPi / 180), 1e-12);
  expectTruthMatchesVoxels(truth, v);
}

TEST_F(DicomWriterTest, InstanceOrdersAndFileNames) {
  const Voxels v = smallVolume();
  SeriesOptions o;
  o.instanceOrder = InstanceOrder::Reversed;
  o.filePrefix = "REV";
  const SeriesTruth reversed = writeSeries(v, o, dir());
  expectFilesMatchTruth(reversed, o);
  for (const WrittenFile& f : reversed.files) EXPECT_EQ(f.instanceNumber, 7 - f.sliceIndex);

  o.instanceOrder = InstanceOrder::Shuffled;
  o.fileNaming = FileNaming::Shuffled;
  o.fileExtension = "";
  o.filePrefix = "SHUF";
  o.seed = 5;
  const SeriesTruth shuffled = writeSeries(v, o, dir());
  expectFilesMatchTruth(shuffled, o);
  std::set<int> instances;
  int inOrder = 0, namedByInstance = 0;
  for (const WrittenFile& f : shuffled.files) {
    instances.insert(f.instanceNumber);
    inOrder += f.instanceNumber == f.sliceIndex + 1;
    const std::string name = fs::path(f.path).filename().string();
    EXPECT_EQ(name.rfind("SHUF", 0), 0u);
    EXPECT_EQ(fs::path(f.path).extension(), "");
    char expected[16];
    std::snprintf(expected, sizeof expected, "SHUF%04d", f.instanceNumber);
    namedByInstance += name == expected;
  }
  EXPECT_EQ(instances, (std::set<int>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_LT(inOrder, 7);
  EXPECT_LT(namedByInstance, 7);

  o.fileNaming = FileNaming::ByUid;
  o.fileExtension = ".dcm";
  const SeriesTruth byUid = writeSeries(v, o, dir());
  for (const WrittenFile& f : byUid.files)
    EXPECT_EQ(fs::path(f.path).filename(), f.sopInstanceUid + ".dcm");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir()), fs::directory_iterator()), 21);
}

class EnhancedTest : public DicomWriterTest, public ::testing::WithParamInterface<TransferSyntax> {};

TEST_P(EnhancedTest, OneMultiFrameFileWithFunctionalGroups) {
  const core::Grid g = withGantryTilt(smallGrid(), 12);
  SeriesOptions o;
  o.enhancedMultiFrame = true;
  o.gantryTiltDeg = 12;
  o.instanceOrder = InstanceOrder::Shuffled;
  o.missingSlices = {2};
  o.transferSyntax = GetParam();
  o.signedPixels = false;
  o.rescaleIntercept = -1024;
  const Voxels v = smallVolume(g);
  const SeriesTruth truth = writeSeries(v, o, dir());
  expectTruthMatchesVoxels(truth, v);
  ASSERT_EQ(truth.files.size(), 1u);
  EXPECT_EQ(truth.files[0].sliceIndex, -1);
  EXPECT_EQ(truth.sopClassUid, "1.2.840.10008.5.1.4.1.1.2.1");
  ASSERT_EQ(truth.frameSliceIndices.size(), 6u);
  EXPECT_FALSE(std::is_sorted(truth.frameSliceIndices.begin(), truth.frameSliceIndices.end()));
  EXPECT_EQ(std::count(truth.frameSliceIndices.begin(), truth.frameSliceIndices.end(), 2), 0);

  const ReadSlice s = readSlice(truth.files[0].path);
  EXPECT_EQ(s.transferSyntaxUid, transferSyntaxUid(GetParam()));
  EXPECT_EQ(s.text(core::tag::SOPClassUID), truth.sopClassUid);
  EXPECT_EQ(s.text(core::tag::NumberOfFrames), "6");
  EXPECT_EQ(s.frames, 6);
  EXPECT_EQ(s.text(core::tag::ImagePositionPatient), "");  // geometry lives in the functional groups
  const core::Grid& t = truth.grid;
  EXPECT_EQ(test::decimals(s.shared, core::tag::PixelSpacing), (std::vector<double>{t.spacingMm.y, t.spacingMm.x}));
  EXPECT_EQ(test::decimals(s.shared, core::tag::ImageOrientationPatient),
            (std::vector<double>{t.direction[0], t.direction[3], t.direction[6], t.direction[1],
                                 t.direction[4], t.direction[7]}));
  EXPECT_EQ(test::decimals(s.shared, core::tag::RescaleIntercept), std::vector<double>{-1024});
  EXPECT_EQ(test::decimals(s.shared, core::tag::RescaleSlope), std::vector<double>{1});
  ASSERT_EQ(s.perFrame.size(), 6u);
  const int64_t sliceSize = int64_t{t.dims[0]} * t.dims[1];
  ASSERT_EQ(static_cast<int64_t>(s.storedValues.size()), 6 * sliceSize);
  for (int f = 0; f < 6; ++f) {
    const int k = truth.frameSliceIndices[f];
    const Vec3 p = truth.slicePositionsLps[k];
    EXPECT_EQ(test::decimals(s.perFrame[f], core::tag::ImagePositionPatient), (std::vector<double>{p.x, p.y, p.z}));
    const std::string stackPosition = test::text(s.perFrame[f], core::tag::InStackPositionNumber);
    ASSERT_EQ(stackPosition.size(), 4u);  // UL, little endian
    uint32_t position = 0;
    for (int b = 3; b >= 0; --b) position = position << 8 | static_cast<uint8_t>(stackPosition[b]);
    EXPECT_EQ(position, static_cast<uint32_t>(k + 1));
    for (int64_t n = 0; n < sliceSize; ++n)
      ASSERT_EQ(s.storedValues[f * sliceSize + n], truth.storedValues[k * sliceSize + n]) << f << " " << n;
  }
}

INSTANTIATE_TEST_SUITE_P(Syntaxes, EnhancedTest,
                         ::testing::Values(TransferSyntax::ExplicitLittleEndian,
                                           TransferSyntax::JpegLsLossless, TransferSyntax::RleLossless),
                         phantom::syntaxTestName);

TEST_F(DicomWriterTest, MissingSliceLeavesAGap) {
  SeriesOptions o;
  o.missingSlices = {3};
  const SeriesTruth truth = writeSeries(smallVolume(), o, dir());
  expectFilesMatchTruth(truth, o);
  ASSERT_EQ(truth.files.size(), 6u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir()), fs::directory_iterator()), 6);
  for (const WrittenFile& f : truth.files) {
    EXPECT_NE(f.sliceIndex, 3);
    EXPECT_EQ(f.instanceNumber, f.sliceIndex + 1);  // instance 4 is missing too
  }
  EXPECT_FALSE(fs::exists(fs::path(dir()) / "IM0004.dcm"));
}

TEST_F(DicomWriterTest, MonochromeOneAndMrKeepValues) {
  SeriesOptions o;
  o.modality = Modality::MR;
  o.monochrome1 = true;
  o.signedPixels = false;
  o.rescaleIntercept = -1100;
  o.seriesDescription = "T1 phantom";
  const Voxels v = smallVolume();
  const SeriesTruth truth = writeSeries(v, o, dir());
  EXPECT_EQ(truth.sopClassUid, "1.2.840.10008.5.1.4.1.1.4");
  expectFilesMatchTruth(truth, o);
  expectTruthMatchesVoxels(truth, v);
}

TEST_F(DicomWriterTest, SeveralSeriesShareAFolderAndAStudy) {
  const Voxels v = smallVolume();
  SeriesOptions a;
  a.studyUid = "1.2.826.0.1.3680043.2.1143.99.1";
  a.filePrefix = "A";
  a.seriesNumber = 1;
  SeriesOptions b = a;
  b.filePrefix = "B";
  b.seriesNumber = 2;
  b.seriesDescription = "second";
  b.transferSyntax = TransferSyntax::RleLossless;
  const SeriesTruth ta = writeSeries(v, a, dir()), tb = writeSeries(v, b, dir());
  EXPECT_EQ(ta.studyUid, a.studyUid);
  EXPECT_EQ(tb.studyUid, a.studyUid);
  EXPECT_NE(ta.seriesUid, tb.seriesUid);
  EXPECT_NE(ta.frameOfReferenceUid, tb.frameOfReferenceUid);
  expectFilesMatchTruth(ta, a);
  expectFilesMatchTruth(tb, b);
  std::set<std::string> uids;
  for (const auto* t : {&ta, &tb})
    for (const WrittenFile& f : t->files) uids.insert(f.sopInstanceUid);
  EXPECT_EQ(uids.size(), 14u);
  for (const std::string& uid : uids) {
    EXPECT_LE(uid.size(), 64u);
    EXPECT_EQ(uid.find_first_not_of("0123456789."), std::string::npos);
  }
}

TEST_F(DicomWriterTest, RefusesToOverwriteAndRejectsBadOptions) {
  const Voxels v = smallVolume();
  writeSeries(v, SeriesOptions{}, dir());
  const auto before = fs::last_write_time(fs::path(dir()) / "IM0001.dcm");
  EXPECT_THROW(writeSeries(v, SeriesOptions{}, dir()), std::runtime_error);
  EXPECT_EQ(fs::last_write_time(fs::path(dir()) / "IM0001.dcm"), before);

  SeriesOptions o;
  o.filePrefix = "X";
  o.bitsStored = 17;
  EXPECT_THROW(writeSeries(v, o, dir()), std::runtime_error);
  o.bitsStored = 16;
  o.rescaleSlope = 0;
  EXPECT_THROW(writeSeries(v, o, dir()), std::runtime_error);
  o.rescaleSlope = 1;
  o.missingSlices = {0, 1, 2, 3, 4, 5, 6};
  EXPECT_THROW(writeSeries(v, o, dir()), std::runtime_error);
  o.missingSlices = {7};
  EXPECT_THROW(writeSeries(v, o, dir()), std::runtime_error);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir()), fs::directory_iterator()), 7);
}

TEST_F(DicomWriterTest, BitsAboveHighBitAreSetButValuesSurviveMasking) {
  SeriesOptions o;
  o.bitsStored = 12;
  o.signedPixels = true;
  o.setBitsAboveHighBit = true;
  const Voxels v = smallVolume();
  const SeriesTruth truth = writeSeries(v, o, dir());
  expectFilesMatchTruth(truth, o);  // the reader keeps the low 12 bits, sign-extended
  expectTruthMatchesVoxels(truth, v);
  // The raw words really carry the extra bits: every word has its top 4 bits set.
  gdcm::Reader reader;
  reader.SetFileName(truth.files[3].path.c_str());
  ASSERT_TRUE(reader.Read());
  const gdcm::ByteValue* raw = reader.GetFile().GetDataSet().GetDataElement(gdcm::Tag(core::tag::PixelData.group, core::tag::PixelData.element)).GetByteValue();
  ASSERT_NE(raw, nullptr);
  std::vector<uint16_t> words(raw->GetLength() / 2);
  std::memcpy(words.data(), raw->GetPointer(), words.size() * 2);
  int positive = 0;
  for (size_t n = 0; n < words.size(); ++n) {
    ASSERT_EQ(words[n] & 0xF000, 0xF000);
    positive += truth.storedValues[3 * words.size() + n] >= 0;
  }
  EXPECT_GT(positive, 100);  // so the set bits differ from plain sign extension
  o.transferSyntax = TransferSyntax::RleLossless;
  o.filePrefix = "RLE";
  EXPECT_THROW(writeSeries(v, o, dir()), std::runtime_error);
}

TEST_F(DicomWriterTest, RejectsGridsNoScannerWrites) {
  Voxels v = smallVolume();
  v.grid.direction = {1, 0.1, 0, 0, 1, 0, 0, 0, 1};  // i and j not orthogonal
  EXPECT_THROW(writeSeries(v, SeriesOptions{}, dir()), std::runtime_error);
  v.grid.direction = {1, 0, 0, 0, 1, 1, 0, 0, 0};  // k in the slice plane
  EXPECT_THROW(writeSeries(v, SeriesOptions{}, dir()), std::runtime_error);
  v.grid.direction = core::kIdentity3;
  v.grid.spacingMm.z = 0;
  EXPECT_THROW(writeSeries(v, SeriesOptions{}, dir()), std::runtime_error);
  v.grid.spacingMm.z = 12;
  v.floatVoxels.pop_back();
  EXPECT_THROW(writeSeries(v, SeriesOptions{}, dir()), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir()));
}

TEST_F(DicomWriterTest, PhantomOverloadAddsSeededNoise) {
  SeriesOptions o;
  o.voxelize.noiseSigma = 10;
  o.voxelize.seed = 9;
  o.rescaleSlope = 0.25;  // fine steps so the noise survives quantisation
  o.rescaleIntercept = -2000;
  o.signedPixels = false;
  const core::Grid g = smallGrid();
  const SeriesTruth truth = writeSeries(demoAnatomy(), g, o, dir());
  expectFilesMatchTruth(truth, o);
  VoxelizeOptions vo = o.voxelize;
  vo.type = core::VoxelType::Float32;
  expectTruthMatchesVoxels(truth, voxelize(demoAnatomy(), g, vo));
  const Voxels clean = smallVolume();
  double sum2 = 0;
  for (int64_t n = 0; n < g.voxelCount(); ++n) sum2 += std::pow(truth.rescaledValue(n) - clean.floatVoxels[n], 2);
  EXPECT_NEAR(std::sqrt(sum2 / g.voxelCount()), 10, 0.5);
}

}  // namespace
}  // namespace phantom
