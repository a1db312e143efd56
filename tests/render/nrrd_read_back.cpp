#include "tests/render/nrrd_read_back.h"

#include <stdexcept>

namespace rendertest {

picking::Vec3 ReadBack::axis(int a) const {
  const io::Geometry& g = volume->geometry;
  return {g.direction[a] * g.spacing[a], g.direction[3 + a] * g.spacing[a], g.direction[6 + a] * g.spacing[a]};
}

picking::Vec3 ReadBack::pixelLps(int col, int row) const {
  const io::Geometry& g = volume->geometry;
  return picking::Vec3{g.origin[0], g.origin[1], g.origin[2]} + double(col) * axis(0) + double(row) * axis(1);
}

float ReadBack::at(int col, int row) const {
  const int64_t n = col + volume->geometry.dims[0] * row;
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
