// Writing a phantom series with the GDCM writer and loading it back through io/, for tests
// that compare what io/ loads with the writer's exact truth.
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>

#include "io/series.h"
#include "tests/io/data_paths.h"
#include "tests/io/nifti_reference.h"
#include "phantom/dicom_writer.h"

namespace iotest {

struct Loaded {
  phantom::SeriesTruth truth;
  io::SeriesInfo info;
  std::shared_ptr<io::Volume> volume;
};

// Writes `voxels` into a fresh scratch folder `folder`, then scans it (expecting one series)
// and loads that series.
inline Loaded writeAndLoad(const std::string& folder, const phantom::Voxels& voxels,
                           const phantom::SeriesOptions& options) {
  const std::string dir = scratchFolder(folder);
  Loaded l;
  l.truth = phantom::writeSeries(voxels, options, dir);
  const auto series = io::scanFolder(dir);
  EXPECT_EQ(series.size(), 1u);
  l.info = series.at(0);
  l.volume = io::loadSeries(l.info);
  return l;
}

// The eight corner voxel centres of the writer's grid, in LPS.
inline std::array<Point, 8> truthCorners(const core::Grid& g) {
  std::array<Point, 8> c{};
  for (int n = 0; n < 8; ++n) {
    const auto p = g.indexToLps((n & 1) ? g.dims[0] - 1 : 0, (n & 2) ? g.dims[1] - 1 : 0, (n & 4) ? g.dims[2] - 1 : 0);
    c[size_t(n)] = {p.x, p.y, p.z};
  }
  return c;
}

}  // namespace iotest
