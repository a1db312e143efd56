// Every real series in ../shared/data against dcm2niix's output for the same files:
// geometry as the set of eight corner voxel centres in LPS (dcm2niix may flip an axis;
// its sform is RAS), pixel statistics of the rescaled values.
#include <gtest/gtest.h>

#include <itkGDCMImageIO.h>

#include <cstdlib>
#include <filesystem>

#include "io/series.h"
#include "tests/io/data_paths.h"
#include "tests/io/nifti_reference.h"

namespace {

using iotest::cornerSetDistance;
using iotest::cornersLps;

constexpr double kCornerToleranceMm = 0.01;  // NIfTI stores the sform as float

bool hasWarning(const io::SeriesInfo& s, const std::string& part) {
  for (const auto& w : s.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

void expectStatsNear(const iotest::Stats& ours, const iotest::Stats& ref, double tolerance) {
  EXPECT_NEAR(ours.min, ref.min, tolerance);
  EXPECT_NEAR(ours.max, ref.max, tolerance);
  EXPECT_NEAR(ours.mean, ref.mean, tolerance);
}

// Runs the installed dcm2niix on `folder` into a scratch folder; returns its NIfTI files.
std::vector<std::string> runDcm2niix(const std::string& folder, const std::string& name) {
  const std::string out = iotest::scratchFolder("dcm2niix-" + name);
  const std::string cmd = "dcm2niix -z n -o '" + out + "' -f '%s_%j' '" + folder + "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return {};
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(out))
    if (e.path().extension() == ".nii") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

bool haveDcm2niix() { return std::system("dcm2niix -h > /dev/null 2>&1") == 0 || std::system("command -v dcm2niix > /dev/null 2>&1") == 0; }

// Corners of one slice file as ITK's GDCMImageIO reads its header: an independent reading
// of ImagePositionPatient, ImageOrientationPatient and PixelSpacing.
std::array<iotest::Point, 4> sliceCornersByItk(const std::string& file) {
  auto gdcmIo = itk::GDCMImageIO::New();
  gdcmIo->SetFileName(file);
  gdcmIo->ReadImageInformation();
  std::array<iotest::Point, 4> c{};
  for (int n = 0; n < 4; ++n) {
    const double i = (n & 1) ? gdcmIo->GetDimensions(0) - 1.0 : 0.0, j = (n & 2) ? gdcmIo->GetDimensions(1) - 1.0 : 0.0;
    for (int r = 0; r < 3; ++r) {
      c[size_t(n)][size_t(r)] = gdcmIo->GetOrigin(0 + unsigned(r)) +
                                gdcmIo->GetDirection(0)[unsigned(r)] * gdcmIo->GetSpacing(0) * i +
                                gdcmIo->GetDirection(1)[unsigned(r)] * gdcmIo->GetSpacing(1) * j;
    }
  }
  return c;
}

TEST(RealSeries, PcaslClassicMatchesDcm2niix) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/mr-philips-pcasl-classic");
  const auto series = io::scanFolder(testsupport::testData("dicom/mr-philips-pcasl-classic"));
  ASSERT_EQ(series.size(), 1u);
  const auto ref = iotest::readNifti(testsupport::testData("dicom/mr-philips-reference/1901_WIP_3DpCASL_cl.nii.gz"));
  const io::SeriesInfo& s = series[0];
  EXPECT_EQ(s.images, 40);
  EXPECT_EQ(s.grid.dims, (std::array<int64_t, 3>{96, 96, 40}));
  EXPECT_LT(cornerSetDistance(cornersLps(s.grid), cornersLps(ref)), kCornerToleranceMm);
  const auto v = io::loadSeries(s);
  EXPECT_EQ(v->type, core::VoxelType::Int16);  // the stored integers; slope 0.1 in the rescale
  EXPECT_NE(v->rescale.slope, 1.0);
  expectStatsNear(iotest::statsOf(*v), iotest::statsOf(ref.values), 1e-4);
}

TEST(RealSeries, PcaslEnhancedEqualsClassic) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/mr-philips-pcasl-enhanced");
  const auto classic = io::scanFolder(testsupport::testData("dicom/mr-philips-pcasl-classic"));
  const auto enhanced = io::scanFolder(testsupport::testData("dicom/mr-philips-pcasl-enhanced"));
  ASSERT_EQ(classic.size(), 1u);
  ASSERT_EQ(enhanced.size(), 1u);
  EXPECT_EQ(enhanced[0].images, 40);
  EXPECT_EQ(enhanced[0].files.size(), 1u);
  EXPECT_LT(cornerSetDistance(cornersLps(enhanced[0].grid), cornersLps(classic[0].grid)), 1e-6);
  const auto ref = iotest::readNifti(testsupport::testData("dicom/mr-philips-reference/1901_WIP_3DpCASL_enh_real.nii.gz"));
  EXPECT_LT(cornerSetDistance(cornersLps(enhanced[0].grid), cornersLps(ref)), kCornerToleranceMm);
  const auto a = io::loadSeries(classic[0]);
  const auto b = io::loadSeries(enhanced[0]);
  ASSERT_EQ(a->type, b->type);
  EXPECT_TRUE(a->rescale == b->rescale);
  EXPECT_EQ(a->int16Voxels, b->int16Voxels);
  EXPECT_EQ(a->floatVoxels, b->floatVoxels);
}

// Voxels whose value differs from the reference voxel at the same place in LPS (each
// reference voxel centre mapped into our grid; an axis may be flipped). For grids without
// shear (orthonormal direction).
int64_t voxelsDifferingFromReference(const io::Volume& v, const iotest::NiftiReference& ref) {
  const core::Grid& g = v.grid;
  int64_t differing = 0;
  size_t n = 0;
  for (int k = 0; k < ref.dims[2]; ++k)
    for (int j = 0; j < ref.dims[1]; ++j)
      for (int i = 0; i < ref.dims[0]; ++i, ++n) {
        std::array<double, 3> lps{};
        for (size_t r = 0; r < 3; ++r) {
          const double* row = &ref.sformRas[r * 4];
          const double ras = row[0] * i + row[1] * j + row[2] * k + row[3];
          lps[r] = r < 2 ? -ras : ras;
        }
        std::array<int64_t, 3> ours{};
        bool inside = true;
        for (size_t a = 0; a < 3; ++a) {
          double along = 0;
          for (size_t r = 0; r < 3; ++r) along += g.direction[r * 3 + a] * (lps[r] - g.originLps[r]);
          const double index = along / g.spacingMm[a];
          ours[a] = std::llround(index);
          inside = inside && std::abs(index - double(ours[a])) < 0.01 && ours[a] >= 0 && ours[a] < g.dims[a];
        }
        const size_t at = size_t((ours[2] * g.dims[1] + ours[1]) * g.dims[0] + ours[0]);
        if (!inside || v.valueAt(int64_t(at)) != ref.values[n]) ++differing;
      }
  return differing;
}

// One Siemens 384x384 mosaic (ImageType ...\MOSAIC) of 35 EPI slices of 64x64, in nine
// transfer syntaxes: each is cut into the 64x64x35 volume dcm2niix writes (its blank 36th
// tile dropped), placed where dcm2niix places it, with identical pixels in all nine.
TEST(RealSeries, NineTransferSyntaxesDecodeToIdenticalPixels) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/transfer-syntaxes");
  std::shared_ptr<io::Volume> first;
  for (int n = 1; n <= 9; ++n) {
    SCOPED_TRACE("file " + std::to_string(n) + ".dcm");
    const auto series = io::scanFolder(testsupport::testData("dicom/transfer-syntaxes/In/" + std::to_string(n) + ".dcm"));
    ASSERT_EQ(series.size(), 1u);
    const io::SeriesInfo& s = series[0];
    EXPECT_EQ(s.images, 1);
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    const auto ref = iotest::readNifti(testsupport::testData("dicom/transfer-syntaxes/Ref/" + std::to_string(n) + ".nii"));
    ASSERT_EQ(ref.dims, (std::array<int, 4>{64, 64, 35, 1}));
    EXPECT_EQ(s.grid.dims, (std::array<int64_t, 3>{64, 64, 35}));
    EXPECT_NEAR(s.grid.spacingMm[2], 3.6, 1e-6);  // SpacingBetweenSlices
    EXPECT_LT(cornerSetDistance(cornersLps(s.grid), cornersLps(ref)), kCornerToleranceMm);
    const auto v = io::loadSeries(s);
    ASSERT_EQ(v->voxelCount(), 64 * 64 * 35);
    if (!first) {
      first = v;
      EXPECT_EQ(voxelsDifferingFromReference(*v, ref), 0);
    } else {
      EXPECT_EQ(v->type, first->type);
      EXPECT_TRUE(v->int16Voxels == first->int16Voxels) << "pixels differ from 1.dcm";
    }
    const auto ours = iotest::statsOf(*v);
    const auto theirs = iotest::statsOf(ref.values);
    EXPECT_EQ(ours.min, theirs.min);
    EXPECT_EQ(ours.max, theirs.max);
    EXPECT_EQ(ours.sum, theirs.sum);
  }
}

TEST(RealSeries, PhilipsEnhancedFieldMapSplitsIntoMagnitudeAndFieldMap) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/mr-enhanced-multiframe/In/Philips");
  const auto series = io::scanFolder(testsupport::testData("dicom/mr-enhanced-multiframe/In/Philips"));
  ASSERT_EQ(series.size(), 2u);  // 64 frames: 32 magnitude + 32 field map under one UID
  const auto magnitudeRef = iotest::readNifti(testsupport::testData("dicom/mr-enhanced-multiframe/Ref/Philips_WIP_B0_NS_801_e1.nii"));
  const auto fieldRef = iotest::readNifti(testsupport::testData("dicom/mr-enhanced-multiframe/Ref/Philips_WIP_B0_NS_801_e2_fieldmaphz.nii"));
  for (const auto& s : series) {
    EXPECT_EQ(s.grid.dims, (std::array<int64_t, 3>{64, 64, 32}));
    EXPECT_LT(cornerSetDistance(cornersLps(s.grid), cornersLps(magnitudeRef)), kCornerToleranceMm);
  }
  const auto magnitude = iotest::statsOf(*io::loadSeries(series[0]));
  const auto field = iotest::statsOf(*io::loadSeries(series[1]));
  // The field map in Hz: DICOM rescale and dcm2niix agree to float precision.
  expectStatsNear(field, iotest::statsOf(fieldRef.values), 0.01);
  // dcm2niix scales the magnitude with Philips' private floating-point slope, we with the
  // standard RescaleSlope: the two differ by one constant factor.
  const auto magRef = iotest::statsOf(magnitudeRef.values);
  EXPECT_EQ(magnitude.min, 0);
  EXPECT_NEAR(magRef.mean / magnitude.mean, magRef.max / magnitude.max, 1e-4 * magRef.max / magnitude.max);
}

TEST(RealSeries, SiemensEnhanced4DLoadsTheFirstVolume) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/mr-enhanced-multiframe/In/Siemens");
  const auto series = io::scanFolder(testsupport::testData("dicom/mr-enhanced-multiframe/In/Siemens"));
  ASSERT_EQ(series.size(), 1u);
  const auto& s = series[0];
  EXPECT_EQ(s.images, 24);
  EXPECT_EQ(s.grid.dims, (std::array<int64_t, 3>{64, 64, 6}));
  EXPECT_TRUE(hasWarning(s, "4 volumes (4D)"));
  const auto ref = iotest::readNifti(testsupport::testData("dicom/mr-enhanced-multiframe/Ref/Siemens_REST1_w_SMS_PF7-8_6.nii"));
  EXPECT_LT(cornerSetDistance(cornersLps(s.grid), cornersLps(ref)), kCornerToleranceMm);
  expectStatsNear(iotest::statsOf(*io::loadSeries(s)), iotest::statsOf(ref.values), 1e-6);
}

TEST(RealSeries, SagittalT1MatchesDcm2niix) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/mr-philips-t1-3d");
  if (!haveDcm2niix()) GTEST_SKIP() << "dcm2niix not installed";
  const auto series = io::scanFolder(testsupport::testData("dicom/mr-philips-t1-3d"));
  ASSERT_EQ(series.size(), 1u);
  const auto refs = runDcm2niix(testsupport::testData("dicom/mr-philips-t1-3d"), "t1");
  ASSERT_EQ(refs.size(), 1u);
  const auto ref = iotest::readNifti(refs[0]);
  EXPECT_EQ(series[0].grid.dims, (std::array<int64_t, 3>{256, 256, 170}));
  EXPECT_LT(cornerSetDistance(cornersLps(series[0].grid), cornersLps(ref)), kCornerToleranceMm);
  // dcm2niix applies Philips' private floating-point scale, we the standard RescaleSlope:
  // the two differ by one constant factor.
  const auto ours = iotest::statsOf(*io::loadSeries(series[0]));
  const auto theirs = iotest::statsOf(ref.values);
  EXPECT_EQ(ours.min, theirs.min);
  EXPECT_NEAR(theirs.mean / ours.mean, theirs.max / ours.max, 1e-4 * theirs.max / ours.max);
}

// Gantry tilt is carried as shear in Geometry::direction (k column = the stack's step
// direction), not resampled. dcm2niix's NIfTI cannot stand as the geometric truth here: its
// uncorrected output keeps the voxels but writes an affine without the shear, and its
// "_Tilt_" output is resampled onto another grid. So the corners are checked against the
// first and last slices' own headers as ITK reads them, and the voxels against dcm2niix's
// uncorrected output (same voxels, untouched).
void checkTiltedSeries(const io::SeriesInfo& s, const std::string& dcm2niixName, const std::string& folder) {
  ASSERT_TRUE(hasWarning(s, "gantry tilt 18.5 degrees"));
  const auto first = sliceCornersByItk(s.files.front());
  const auto last = sliceCornersByItk(s.files.back());
  std::array<iotest::Point, 8> truth{};
  for (size_t n = 0; n < 4; ++n) {
    truth[n] = first[n];
    truth[n + 4] = last[n];
  }
  const auto ours = cornersLps(s.grid);
  EXPECT_LT(cornerSetDistance(ours, truth), kCornerToleranceMm);
  EXPECT_LT(cornerSetDistance(truth, ours), kCornerToleranceMm);
  if (!haveDcm2niix()) return;
  for (const std::string& nii : runDcm2niix(folder, dcm2niixName)) {
    if (nii.find("Tilt") != std::string::npos) continue;
    const auto ref = iotest::readNifti(nii);
    if (ref.dims[2] != int(s.images)) continue;
    const auto ourStats = iotest::statsOf(*io::loadSeries(s));
    if (s.grid.dims[2] == ref.dims[2]) {
      expectStatsNear(ourStats, iotest::statsOf(ref.values), 1e-6);
    } else {  // resampled for uneven gaps: interpolated values stay within the originals
      const auto refStats = iotest::statsOf(ref.values);
      EXPECT_GE(ourStats.min, refStats.min);
      EXPECT_LE(ourStats.max, refStats.max);
    }
    return;
  }
  ADD_FAILURE() << "dcm2niix wrote no untilted NIfTI with " << s.images << " slices";
}

TEST(RealSeries, PhilipsTiltedCtCornersMatchItsSlices) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/ct-philips-phantom");
  const auto series = io::scanFolder(testsupport::testData("dicom/ct-philips-phantom"));
  ASSERT_EQ(series.size(), 2u);  // DICOMDIR and DIRFILE objects are not images
  const io::SeriesInfo* tilted = nullptr;
  for (const auto& s : series) {
    if (s.images == 54) tilted = &s;
  }
  ASSERT_NE(tilted, nullptr);
  EXPECT_EQ(tilted->grid.dims, (std::array<int64_t, 3>{512, 512, 54}));
  EXPECT_FALSE(hasWarning(*tilted, "uneven"));
  checkTiltedSeries(*tilted, "philips", testsupport::testData("dicom/ct-philips-phantom/S21610"));
}

TEST(RealSeries, PhilipsPlainCtMatchesDcm2niix) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/ct-philips-phantom/S21570");
  if (!haveDcm2niix()) GTEST_SKIP() << "dcm2niix not installed";
  const auto series = io::scanFolder(testsupport::testData("dicom/ct-philips-phantom/S21570"));
  ASSERT_EQ(series.size(), 1u);
  EXPECT_TRUE(series[0].warnings.empty());
  const auto refs = runDcm2niix(testsupport::testData("dicom/ct-philips-phantom/S21570"), "philips-plain");
  ASSERT_EQ(refs.size(), 1u);
  const auto ref = iotest::readNifti(refs[0]);
  EXPECT_LT(cornerSetDistance(cornersLps(series[0].grid), cornersLps(ref)), kCornerToleranceMm);
  const auto v = io::loadSeries(series[0]);
  EXPECT_EQ(v->type, core::VoxelType::Int16);  // 12-bit unsigned, intercept -1024
  expectStatsNear(iotest::statsOf(*v), iotest::statsOf(ref.values), 1e-6);
}

TEST(RealSeries, GeTiltedCtWithUnevenGapsIsResampledOntoItsSlices) {
  SIGHTLINE_REQUIRE_TEST_DATA("dicom/ct-ge-head-tilt");
  const auto series = io::scanFolder(testsupport::testData("dicom/ct-ge-head-tilt"));
  ASSERT_EQ(series.size(), 1u);
  const auto& s = series[0];
  EXPECT_EQ(s.images, 28);
  EXPECT_TRUE(hasWarning(s, "uneven slice spacing"));
  checkTiltedSeries(s, "ge", testsupport::testData("dicom/ct-ge-head-tilt"));
}

TEST(RealSeries, ClassicVolumesLoadThroughTheirHeaders) {
  SIGHTLINE_REQUIRE_TEST_DATA("volumes/voreen/nucleon.nrrd");
  const auto nrrd = io::loadSeries(io::scanFolder(testsupport::testData("volumes/voreen/nucleon.nrrd")).at(0));
  const auto vvd = io::loadSeries(io::scanFolder(testsupport::testData("volumes/voreen/nucleon.vvd")).at(0));
  EXPECT_EQ(nrrd->grid.dims, (std::array<int64_t, 3>{41, 41, 41}));
  EXPECT_EQ(nrrd->type, core::VoxelType::Int16);
  EXPECT_EQ(nrrd->int16Voxels, vvd->int16Voxels);  // same raw file, two headers
  EXPECT_NEAR(vvd->grid.spacingMm[0], 0.04878049, 1e-8);
  const auto walnut = io::loadSeries(io::scanFolder(testsupport::testData("volumes/voreen/walnut.vvd")).at(0));
  EXPECT_EQ(walnut->grid.dims, (std::array<int64_t, 3>{128, 96, 114}));
  EXPECT_EQ(walnut->type, core::VoxelType::Int16);  // uint16 whose values fit
  const auto hydrogen = io::loadSeries(io::scanFolder(testsupport::testData("volumes/inviwo/hydrogenatom.dat")).at(0));
  EXPECT_EQ(hydrogen->grid.dims, (std::array<int64_t, 3>{128, 128, 128}));
  // The raw bytes are the truth: uint8 widened without change.
  std::ifstream raw(testsupport::testData("volumes/inviwo/hydrogenatom.raw"), std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(raw)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), hydrogen->int16Voxels.size());
  EXPECT_TRUE(std::equal(bytes.begin(), bytes.end(), hydrogen->int16Voxels.begin()));
}

}  // namespace
