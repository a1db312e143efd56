// The one NRRD writer (io/nrrd_writer) against ITK's NRRD reader, a peer implementation of the
// format: a plane image with pixel spacings (the CPR's) and a volume with LPS geometry (the
// reslice's), and failures that leave no file.
#include <gtest/gtest.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkMetaDataObject.h>
#include <itkNrrdImageIO.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "io/nrrd_writer.h"

namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("sightline-nrrd-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

template <unsigned N>
typename itk::Image<float, N>::Pointer readWithItk(const fs::path& file) {
  auto reader = itk::ImageFileReader<itk::Image<float, N>>::New();
  reader->SetImageIO(itk::NrrdImageIO::New());
  reader->SetFileName(file.string());
  reader->Update();
  return reader->GetOutput();
}

TEST(NrrdWriter, ItkReadsBackAPlaneImagesSizesSpacingKeyValuesAndValues) {
  io::NrrdImage img;
  img.dimension = 2;
  img.lps = false;
  img.sizes = {7, 5, 1};
  img.spacingsMm = {0.25, 0.4, 1};
  for (int i = 0; i < 35; ++i) img.values.push_back(i == 3 ? NAN : -1000.5f + 37.25f * i);
  img.keyValues = {{"sightline_mode", "straightened"}};
  const fs::path file = scratch() / "cpr.nrrd";
  io::writeNrrd(file.string(), img);
  const auto out = readWithItk<2>(file);
  const auto size = out->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 7u);
  EXPECT_EQ(size[1], 5u);
  EXPECT_DOUBLE_EQ(out->GetSpacing()[0], 0.25);
  EXPECT_DOUBLE_EQ(out->GetSpacing()[1], 0.4);
  std::string mode;
  EXPECT_TRUE(itk::ExposeMetaData<std::string>(out->GetMetaDataDictionary(), "sightline_mode", mode));
  EXPECT_EQ(mode, "straightened");
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      const float v = out->GetPixel({{x, y}});
      if (y * 7 + x == 3)
        EXPECT_TRUE(std::isnan(v));
      else
        EXPECT_EQ(v, img.values[y * 7 + x]) << x << "," << y;
    }
  fs::remove_all(file.parent_path());
}

TEST(NrrdWriter, ItkReadsBackAVolumesLpsOriginAndAxes) {
  io::NrrdImage img;
  img.sizes = {4, 3, 2};
  img.originLps = {-12.5, 30.25, 7};
  const double c = std::cos(0.3), s = std::sin(0.3);
  img.axesLps = {{{0.5 * c, 0.5 * s, 0}, {-0.8 * s, 0.8 * c, 0}, {0, 0, 2.5}}};
  for (int i = 0; i < 24; ++i) img.values.push_back(float(i) * 1.5f - 3);
  const fs::path file = scratch() / "plane.nrrd";
  io::writeNrrd(file.string(), img);
  const auto out = readWithItk<3>(file);
  for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(out->GetOrigin()[a], img.originLps[a]);
  const double spacing[3] = {0.5, 0.8, 2.5};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(out->GetSpacing()[a], spacing[a], 1e-12);
    for (int r = 0; r < 3; ++r)  // ITK's direction columns are the unit axes
      EXPECT_NEAR(out->GetDirection()[r][a], img.axesLps[a][r] / spacing[a], 1e-12) << r << "," << a;
  }
  EXPECT_EQ(out->GetPixel({{3, 2, 1}}), img.values[23]);
  EXPECT_EQ(out->GetPixel({{1, 0, 1}}), img.values[13]);
  fs::remove_all(file.parent_path());
}

TEST(NrrdWriter, AnUnwritablePathOrABadImageThrowsAndLeavesNothing) {
  io::NrrdImage img;
  img.values = {1};
  const fs::path dir = scratch();
  EXPECT_THROW(io::writeNrrd((dir / "missing" / "x.nrrd").string(), img), std::runtime_error);
  EXPECT_THROW(io::writeNrrd(dir.string(), img), std::runtime_error);  // a folder
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(io::writeNrrd((dir / "e.nrrd").string(), io::NrrdImage{}), std::runtime_error);  // no values
  io::NrrdImage badKey = img;
  badKey.keyValues = {{"a:b", "c"}};
  EXPECT_THROW(io::writeNrrd((dir / "k.nrrd").string(), badKey), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace

// A label map (segment --out): uchar voxels with the LPS geometry, read by ITK as unsigned char.
TEST(NrrdWriter, ItkReadsBackALabelMapAsUnsignedChar) {
  io::NrrdImage img;
  img.sizes = {4, 3, 2};
  img.originLps = {1, 2, 3};
  img.axesLps = {{{0.7, 0, 0}, {0, 0.6, 0}, {0, 0, 1.5}}};
  for (int i = 0; i < 24; ++i) img.labels.push_back(uint8_t(i % 3));
  img.keyValues = {{"Segment0_LabelValue", "1"}};
  const fs::path file = scratch() / "label.nrrd";
  io::writeNrrd(file.string(), img);
  auto reader = itk::ImageFileReader<itk::Image<unsigned char, 3>>::New();
  reader->SetImageIO(itk::NrrdImageIO::New());
  reader->SetFileName(file.string());
  reader->Update();
  const auto out = reader->GetOutput();
  EXPECT_EQ(reader->GetImageIO()->GetComponentType(), itk::IOComponentEnum::UCHAR);
  EXPECT_NEAR(out->GetSpacing()[2], 1.5, 1e-12);
  EXPECT_EQ(out->GetPixel({{3, 2, 1}}), img.labels[23]);
  EXPECT_EQ(out->GetPixel({{1, 0, 1}}), img.labels[13]);
  img.values.push_back(1);  // both kinds of voxels: refused
  EXPECT_THROW(io::writeNrrd((scratch() / "both.nrrd").string(), img), std::runtime_error);
  fs::remove_all(file.parent_path());
}
