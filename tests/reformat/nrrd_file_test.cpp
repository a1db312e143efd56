// The NRRD writer against ITK's NRRD reader (a peer implementation of the format).
#include <gtest/gtest.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkNrrdImageIO.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "reformat/nrrd_file.h"

namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("sightline-nrrd-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(NrrdFile, ItkReadsBackSizesSpacingAndValues) {
  reformat::Image img;
  img.width = 7;
  img.height = 5;
  img.pixelXMm = 0.25;
  img.pixelYMm = 0.4;
  for (int i = 0; i < 35; ++i) img.values.push_back(i == 3 ? NAN : -1000.5f + 37.25f * i);
  const fs::path file = scratch() / "cpr.nrrd";
  reformat::writeNrrd(file.string(), img, {{"sightline_mode", "straightened"}});
  using ImageType = itk::Image<float, 2>;
  auto reader = itk::ImageFileReader<ImageType>::New();
  reader->SetImageIO(itk::NrrdImageIO::New());
  reader->SetFileName(file.string());
  reader->Update();
  const ImageType* out = reader->GetOutput();
  const auto size = out->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], 7u);
  EXPECT_EQ(size[1], 5u);
  EXPECT_DOUBLE_EQ(out->GetSpacing()[0], 0.25);
  EXPECT_DOUBLE_EQ(out->GetSpacing()[1], 0.4);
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

TEST(NrrdFile, AnUnwritablePathThrowsAndLeavesNothing) {
  reformat::Image img;
  img.width = img.height = 1;
  img.values = {1};
  const fs::path dir = scratch();
  EXPECT_THROW(reformat::writeNrrd((dir / "missing" / "x.nrrd").string(), img), std::runtime_error);
  EXPECT_THROW(reformat::writeNrrd(dir.string(), img), std::runtime_error);  // a folder
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(reformat::writeNrrd((dir / "e.nrrd").string(), reformat::Image{}), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "e.nrrd"));
  fs::remove_all(dir);
}

}  // namespace
