#include "tests/render/nrrd_read_back.h"

#include <stdexcept>

namespace rendertest {

core::Vec3 ReadBack::axis(int a) const {
  const core::Grid& g = volume->grid;
  return g.spacingMm[a] * core::column(g.direction, a);
}

core::Vec3 ReadBack::pixelLps(int col, int row) const {
  return volume->grid.originLps + double(col) * axis(0) + double(row) * axis(1);
}

float ReadBack::at(int col, int row) const {
  const int64_t n = col + volume->grid.dims[0] * row;
  return volume->type == io::VoxelType::Float32 ? volume->floatVoxels[n] : volume->int16Voxels[n];
}

ReadBack readNrrd(const std::string& path) {
  const auto series = io::scanFolder(path);
  if (series.size() != 1) throw std::runtime_error("expected one volume in " + path);
  ReadBack r;
  r.info = series[0];
  r.volume = io::loadSeries(r.info);
  return r;
}

}  // namespace rendertest
