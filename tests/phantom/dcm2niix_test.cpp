// An independent reader agrees with the writer's ground truth: dcm2niix (a widely trusted
// converter) turns written series into NIfTI, and every NIfTI voxel, mapped through its
// sform to LPS, must land on a truth voxel centre with the same rescaled value.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "phantom/anatomy.h"
#include "phantom/dicom_writer.h"

namespace phantom {
namespace {

namespace fs = std::filesystem;

struct Nifti {
  std::array<int, 3> dims{};
  std::array<std::array<double, 4>, 3> srowRas{};
  std::vector<double> values;  // scaled by scl_slope/scl_inter
};

template <class T>
T readAt(const std::vector<char>& bytes, size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}

Nifti readNifti(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 352 || readAt<int32_t>(bytes, 0) != 348) throw std::runtime_error("not NIfTI-1");
  Nifti n;
  for (int i = 0; i < 3; ++i) n.dims[i] = readAt<int16_t>(bytes, 42 + 2 * i);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) n.srowRas[r][c] = readAt<float>(bytes, 280 + 16 * r + 4 * c);
  const int16_t datatype = readAt<int16_t>(bytes, 70);
  const size_t offset = static_cast<size_t>(readAt<float>(bytes, 108));
  double slope = readAt<float>(bytes, 112), inter = readAt<float>(bytes, 116);
  if (slope == 0) slope = 1, inter = 0;
  const size_t count = size_t(n.dims[0]) * n.dims[1] * n.dims[2];
  for (size_t i = 0; i < count; ++i) {
    double raw;
    if (datatype == 4) raw = readAt<int16_t>(bytes, offset + 2 * i);
    else if (datatype == 512) raw = readAt<uint16_t>(bytes, offset + 2 * i);
    else throw std::runtime_error("unexpected NIfTI datatype " + std::to_string(datatype));
    n.values.push_back(raw * slope + inter);
  }
  return n;
}

class Dcm2niixTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v dcm2niix >/dev/null 2>&1") != 0)
      GTEST_SKIP() << "dcm2niix not installed (scripts/setup installs it)";
    root_ = fs::temp_directory_path() / ("sightline-phantom-dcm2niix-" + std::to_string(getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Writes the series, converts it and compares every voxel with the truth.
  void expectAgreement(const core::Grid& grid, SeriesOptions o) {
    const fs::path dicom = root_ / "dicom", nifti = root_ / "nifti";
    VoxelizeOptions vo;
    vo.type = core::VoxelType::Float32;
    const SeriesTruth truth = writeSeries(voxelize(demoAnatomy(), grid, vo), o, dicom.string());
    fs::create_directories(nifti);
    const std::string cmd = "dcm2niix -z n -b n -f out -o '" + nifti.string() + "' '" +
                            dicom.string() + "' >'" + (root_ / "log.txt").string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
    const Nifti n = readNifti(nifti / "out.nii");
    ASSERT_EQ(int64_t{n.dims[0]} * n.dims[1] * n.dims[2], truth.grid.voxelCount());

    // Truth grid inverse: LPS -> continuous (i, j, k).
    const core::Grid& g = truth.grid;
    const Mat3& d = g.direction;
    const double det = d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
                       d[2] * (d[3] * d[7] - d[4] * d[6]);
    const Mat3 inv{(d[4] * d[8] - d[5] * d[7]) / det, (d[2] * d[7] - d[1] * d[8]) / det,
                   (d[1] * d[5] - d[2] * d[4]) / det, (d[5] * d[6] - d[3] * d[8]) / det,
                   (d[0] * d[8] - d[2] * d[6]) / det, (d[2] * d[3] - d[0] * d[5]) / det,
                   (d[3] * d[7] - d[4] * d[6]) / det, (d[1] * d[6] - d[0] * d[7]) / det,
                   (d[0] * d[4] - d[1] * d[3]) / det};
    int64_t index = 0;
    for (int k = 0; k < n.dims[2]; ++k)
      for (int j = 0; j < n.dims[1]; ++j)
        for (int i = 0; i < n.dims[0]; ++i, ++index) {
          Vec3 ras;
          for (int r = 0; r < 3; ++r)
            ras[r] = n.srowRas[r][0] * i + n.srowRas[r][1] * j + n.srowRas[r][2] * k + n.srowRas[r][3];
          const Vec3 lps{-ras.x, -ras.y, ras.z};
          const Vec3 ijk = mul(inv, lps - g.originLps);
          const Vec3 t{ijk.x / g.spacingMm.x, ijk.y / g.spacingMm.y, ijk.z / g.spacingMm.z};
          const int ti = int(std::lround(t.x)), tj = int(std::lround(t.y)), tk = int(std::lround(t.z));
          // sform is float32: positions agree to float precision of a ~200 mm coordinate.
          ASSERT_NEAR(t.x, ti, 1e-3);
          ASSERT_NEAR(t.y, tj, 1e-3);
          ASSERT_NEAR(t.z, tk, 1e-3);
          ASSERT_TRUE(ti >= 0 && tj >= 0 && tk >= 0 && ti < g.dims[0] && tj < g.dims[1] && tk < g.dims[2]);
          ASSERT_EQ(n.values[index],
                    truth.rescaledValue(ti + int64_t{g.dims[0]} * (tj + int64_t{g.dims[1]} * tk)));
        }
  }

  fs::path root_;
};

core::Grid smallGrid() {
  core::Grid g;
  g.dims = {40, 30, 9};
  g.spacingMm = {9, 8.5, 12};
  g.originLps = {-175.5, -123.25, -30};
  return g;
}

TEST_F(Dcm2niixTest, AxialUnsignedWithIntercept) {
  SeriesOptions o;
  o.signedPixels = false;
  o.bitsStored = 12;
  o.rescaleIntercept = -1024;
  expectAgreement(smallGrid(), o);
}

TEST_F(Dcm2niixTest, ObliqueReversedAndShuffledFiles) {
  core::Grid g = smallGrid();
  g.direction = {0.6, 0, 0.8, 0.8, 0, -0.6, 0, 1, 0};
  g.originLps = {-120, -90, -100};
  SeriesOptions o;
  o.instanceOrder = InstanceOrder::Reversed;
  o.fileNaming = FileNaming::Shuffled;
  expectAgreement(g, o);
}

TEST_F(Dcm2niixTest, JpegLosslessWithSlope) {
  SeriesOptions o;
  o.transferSyntax = TransferSyntax::JpegLossless;
  o.rescaleSlope = 0.5;
  o.rescaleIntercept = -1000;
  expectAgreement(smallGrid(), o);
}

TEST_F(Dcm2niixTest, EnhancedMultiFrameWithShuffledFrames) {
  core::Grid g = smallGrid();
  g.direction = {0.6, 0, 0.8, 0.8, 0, -0.6, 0, 1, 0};
  SeriesOptions o;
  o.enhancedMultiFrame = true;
  o.instanceOrder = InstanceOrder::Shuffled;
  expectAgreement(g, o);
}

}  // namespace
}  // namespace phantom
