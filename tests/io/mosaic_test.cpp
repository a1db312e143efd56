// Siemens mosaics from the phantom writer: the same voxels written as a mosaic and as one
// file per slice must load to the same volume, in the same place, equal to the writer's
// truth; plus the CSA header parser on damaged input. The real mosaic is checked against
// dcm2niix in real_series_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/mosaic.h"
#include "io/series.h"
#include "tests/io/data_paths.h"
#include "tests/io/nifti_reference.h"
#include "tests/io/phantom_series.h"
#include "phantom/anatomy.h"
#include "phantom/dicom_writer.h"

namespace {

using phantom::SeriesOptions;
using phantom::SiemensMosaic;

// 12 x 10 voxels (not square: rows and columns cannot be mixed up) of 15 x 17.5 mm, 7
// slices (a 3 x 3 mosaic with two blank tiles) 20 mm apart, rotated about an oblique axis,
// across the demo abdomen.
core::Grid obliqueGrid() {
  core::Grid g;
  g.dims = {12, 10, 7};
  g.spacingMm = {15, 17.5, 20};
  g.originLps = {-80.5, -70.25, -60};
  const double a = 0.4, b = 0.3;
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  g.direction = {ca, -sa * cb, sa * sb, sa, ca * cb, -ca * sb, 0, sb, cb};
  return g;
}

// Slices stepping against the row x column normal (a descending acquisition).
core::Grid descendingGrid() {
  core::Grid g = obliqueGrid();
  for (int r = 0; r < 3; ++r) g.direction[size_t(r * 3 + 2)] *= -1;
  return g;
}

// Every voxel its own value, so a misplaced tile, row or column shows.
phantom::Voxels uniqueVoxels(const core::Grid& grid) {
  phantom::Voxels v;
  v.grid = grid;
  v.type = core::VoxelType::Int16;
  for (int k = 0; k < grid.dims[2]; ++k)
    for (int j = 0; j < grid.dims[1]; ++j)
      for (int i = 0; i < grid.dims[0]; ++i) v.int16Voxels.push_back(int16_t(i + 16 * j + 256 * k));
  return v;
}

phantom::Voxels anatomyVoxels(const core::Grid& grid) {
  phantom::VoxelizeOptions o;
  o.type = core::VoxelType::Float32;
  return phantom::voxelize(phantom::demoAnatomy(), grid, o);
}

using iotest::Loaded;
using iotest::truthCorners;

Loaded writeAndLoad(const std::string& name, const phantom::Voxels& voxels, SeriesOptions options) {
  options.modality = phantom::Modality::MR;
  return iotest::writeAndLoad("mosaic-" + name, voxels, options);
}

// The mosaic against the same voxels written one file per slice (the loader's plain path)
// and against the writer's truth: geometry, and every voxel.
void expectSameAsSlices(const Loaded& mosaic, const Loaded& slices) {
  const core::Grid& g = mosaic.truth.grid;
  EXPECT_EQ(mosaic.info.images, 1);
  EXPECT_EQ(mosaic.info.files.size(), 1u);
  EXPECT_TRUE(mosaic.info.warnings.empty()) << mosaic.info.warnings.front();
  EXPECT_EQ(mosaic.info.grid.dims, (std::array<int64_t, 3>{g.dims[0], g.dims[1], g.dims[2]}));
  EXPECT_EQ(mosaic.info.grid.dims, slices.info.grid.dims);
  EXPECT_LT(iotest::cornerSetDistance(iotest::cornersLps(mosaic.info.grid), truthCorners(g)), 1e-6);
  // Not only the corner set: origin, spacing and axes in the same order as the slices'.
  for (size_t a = 0; a < 3; ++a) {
    EXPECT_NEAR(mosaic.info.grid.originLps[a], slices.info.grid.originLps[a], 1e-6) << a;
    EXPECT_NEAR(mosaic.info.grid.spacingMm[a], slices.info.grid.spacingMm[a], 1e-6) << a;
  }
  for (size_t n = 0; n < 9; ++n)
    EXPECT_NEAR(mosaic.info.grid.direction[n], slices.info.grid.direction[n], 1e-6) << n;
  ASSERT_EQ(mosaic.volume->type, core::VoxelType::Int16);
  EXPECT_TRUE(mosaic.volume->int16Voxels == slices.volume->int16Voxels) << "voxels differ from the slice files";
}

TEST(Mosaic, ObliqueAnatomyEqualsItsSliceFiles) {
  const phantom::Voxels v = anatomyVoxels(obliqueGrid());
  SeriesOptions o;
  o.siemensMosaic = SiemensMosaic::Both;
  const Loaded mosaic = writeAndLoad("oblique", v, o);
  const Loaded slices = writeAndLoad("oblique-slices", v, {});
  expectSameAsSlices(mosaic, slices);
  // Ascending: k runs as the writer's grid, so voxels match its truth index for index.
  int64_t wrong = 0;
  for (int64_t n = 0; n < mosaic.truth.grid.voxelCount(); ++n)
    if (mosaic.volume->int16Voxels[size_t(n)] != mosaic.truth.rescaledValue(n)) ++wrong;
  EXPECT_EQ(wrong, 0);
}

TEST(Mosaic, DescendingFromCsaHeaderOnly) {
  const phantom::Voxels v = uniqueVoxels(descendingGrid());
  SeriesOptions o;
  o.siemensMosaic = SiemensMosaic::CsaHeader;
  expectSameAsSlices(writeAndLoad("descending", v, o), writeAndLoad("descending-slices", v, {}));
}

TEST(Mosaic, CountFromPrivateTagOnlyCompressed) {
  const phantom::Voxels v = uniqueVoxels(obliqueGrid());
  SeriesOptions o;
  o.siemensMosaic = SiemensMosaic::PrivateTag;
  o.transferSyntax = phantom::TransferSyntax::JpegLossless;
  expectSameAsSlices(writeAndLoad("private-tag", v, o), writeAndLoad("private-tag-slices", v, {}));
}

TEST(Mosaic, OneSliceIsOneTile) {
  core::Grid g = obliqueGrid();
  g.dims[2] = 1;
  const phantom::Voxels v = uniqueVoxels(g);
  SeriesOptions o;
  o.siemensMosaic = SiemensMosaic::Both;
  expectSameAsSlices(writeAndLoad("one", v, o), writeAndLoad("one-slices", v, {}));
}

// fMRI: one mosaic per time point under one SeriesInstanceUID.
TEST(Mosaic, TimeSeriesOfMosaicsIs4D) {
  const std::string dir = iotest::scratchFolder("mosaic-4d");
  SeriesOptions o;
  o.modality = phantom::Modality::MR;
  o.siemensMosaic = SiemensMosaic::Both;
  o.seriesUid = "1.2.826.0.1.3680043.2.1143.4242";
  o.filePrefix = "A";
  const phantom::Voxels v = uniqueVoxels(obliqueGrid());
  phantom::writeSeries(v, o, dir);
  o.filePrefix = "B";
  phantom::writeSeries(v, o, dir);
  const auto series = io::scanFolder(dir);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].images, 2);
  EXPECT_EQ(series[0].grid.dims, (std::array<int64_t, 3>{12, 10, 7}));
  ASSERT_EQ(series[0].warnings.size(), 1u);
  EXPECT_EQ(series[0].warnings[0], "series holds 2 volumes (4D) of 7 slices; loaded the first");
  EXPECT_EQ(io::loadSeries(series[0])->int16Voxels.size(), size_t(12 * 10 * 7));
}

// A mosaic whose (0019,100A) count is patched in the file's bytes (explicit VR little
// endian: tag, "US", length 2, value).
io::SeriesInfo scanWithTileCount(const std::string& name, uint16_t count) {
  core::Grid g = obliqueGrid();
  SeriesOptions o;
  o.modality = phantom::Modality::MR;
  o.siemensMosaic = SiemensMosaic::PrivateTag;
  const std::string dir = iotest::scratchFolder("mosaic-" + name);
  const std::string path = phantom::writeSeries(uniqueVoxels(g), o, dir).files.front().path;
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const size_t at = bytes.find(std::string("\x19\x00\x0a\x10US\x02\x00", 8));
  EXPECT_NE(at, std::string::npos);
  file.seekp(std::streamoff(at + 8));
  const char value[2] = {char(count & 0xff), char(count >> 8)};
  file.write(value, 2);
  file.close();
  const auto series = io::scanFolder(dir);
  EXPECT_EQ(series.size(), 1u);
  return series.at(0);
}

TEST(Mosaic, UnusableTileCountKeepsTheImageWhole) {
  // 7 slices of 12x10: a 36x30 mosaic. 17 tiles would be 5 to a row, which 36 columns cannot hold.
  const io::SeriesInfo none = scanWithTileCount("count-0", 0);
  EXPECT_EQ(none.grid.dims, (std::array<int64_t, 3>{36, 30, 1}));
  ASSERT_EQ(none.warnings.size(), 1u);
  EXPECT_EQ(none.warnings[0], "Siemens mosaic without NumberOfImagesInMosaic: loaded as the 2D mosaic image");
  const io::SeriesInfo odd = scanWithTileCount("count-17", 17);
  EXPECT_EQ(odd.grid.dims, (std::array<int64_t, 3>{36, 30, 1}));
  ASSERT_EQ(odd.warnings.size(), 1u);
  EXPECT_EQ(odd.warnings[0], "Siemens mosaic of 17 images does not tile its 36x30 image: loaded as the 2D mosaic image");
  EXPECT_EQ(io::loadSeries(odd)->voxelCount(), 36 * 30);
  // 9 tiles (the 3x3 grid, blank ones included) split fine: two slices of zeros more.
  EXPECT_EQ(scanWithTileCount("count-9", 9).grid.dims, (std::array<int64_t, 3>{12, 10, 9}));
}

// The writer's mosaic convention is not only ours: dcm2niix cuts the same file into the
// same volume at the same place.
TEST(Mosaic, Dcm2niixAgreesOnTheSyntheticMosaic) {
  if (std::system("command -v dcm2niix > /dev/null 2>&1") != 0) GTEST_SKIP() << "dcm2niix not installed";
  const phantom::Voxels v = uniqueVoxels(descendingGrid());
  SeriesOptions o;
  o.siemensMosaic = SiemensMosaic::Both;
  const Loaded mosaic = writeAndLoad("dcm2niix-in", v, o);
  const std::string out = iotest::scratchFolder("mosaic-dcm2niix-out");
  const std::string in = std::filesystem::path(mosaic.truth.files.front().path).parent_path().string();
  const std::string cmd = "dcm2niix -z n -o '" + out + "' -f mosaic '" + in + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto ref = iotest::readNifti(out + "/mosaic.nii");
  EXPECT_EQ(ref.dims, (std::array<int, 4>{12, 10, 7, 1}));
  EXPECT_LT(iotest::cornerSetDistance(iotest::cornersLps(mosaic.info.grid), iotest::cornersLps(ref)), 1e-3);
  const auto ours = iotest::statsOf(*mosaic.volume);
  const auto theirs = iotest::statsOf(ref.values);
  EXPECT_EQ(ours.min, theirs.min);
  EXPECT_EQ(ours.max, theirs.max);
  EXPECT_EQ(ours.sum, theirs.sum);
}

// A CSA header with one element "N" of VR "US" holding `value` (SV10 layout).
std::string csaWithOneElement(const std::string& value) {
  std::string csa("SV10\4\3\2\1", 8);
  auto int32 = [&csa](int32_t v) {
    for (int b = 0; b < 4; ++b) csa += char((uint32_t(v) >> (8 * b)) & 0xFF);
  };
  int32(1);
  int32(77);
  std::string name = "NumberOfImagesInMosaic";
  name.resize(64, '\0');
  csa += name;
  int32(1);
  csa += std::string("US\0\0", 4);
  int32(3);
  int32(1);
  int32(77);
  const int32_t length = int32_t(value.size() + 1);
  for (int32_t x : {length, length, 77, length}) int32(x);
  csa += value;
  csa.append(4 - value.size() % 4, '\0');
  return csa;
}

TEST(Mosaic, CsaParserReadsItemsAndRefusesDamagedHeaders) {
  const std::string good = csaWithOneElement("35      ");
  EXPECT_EQ(io::detail::csaItems(good, "NumberOfImagesInMosaic"), (std::vector<std::string>{"35"}));
  EXPECT_TRUE(io::detail::csaItems(good, "SliceNormalVector").empty());
  // Every truncation before the value's last byte, and an item claiming more bytes than
  // there are: nothing, and no read past the end (ASan).
  const size_t valueEnd = 16 + 84 + 16 + 9;
  for (size_t n = 0; n < valueEnd; ++n)
    EXPECT_TRUE(io::detail::csaItems(good.substr(0, n), "NumberOfImagesInMosaic").empty()) << n;
  std::string longItem = good;
  longItem[16 + 84 + 4] = char(0x7f);  // the item's length
  EXPECT_TRUE(io::detail::csaItems(longItem, "NumberOfImagesInMosaic").empty());
  std::string manyTags = good;
  manyTags[11] = char(0x7f);  // 2 billion tags
  EXPECT_TRUE(io::detail::csaItems(manyTags, "NumberOfImagesInMosaic").empty());
}

}  // namespace
