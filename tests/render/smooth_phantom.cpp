#include "tests/render/smooth_phantom.h"

#include <cmath>

namespace consistency {

double smoothFieldHu(core::Vec3 p, core::Vec3 c) {
  using core::Vec3;
  struct Blob {
    Vec3 offsetMm;
    double sigmaMm, amplitudeHu;
  };
  // Overlapping blobs of different sizes and strengths: soft and dense structures side by
  // side, so the accumulated opacity covers the whole 0..1 range across the image.
  static const Blob blobs[] = {{{0, 0, 0}, 7.0, 1300},   {{9, -6, 4}, 4.0, 1700},
                               {{-10, 5, -3}, 5.0, 900}, {{3, 10, -8}, 3.0, 1900},
                               {{-6, -9, 9}, 6.0, 700}, {{5, 3, 14}, 4.5, 1500}};
  const Vec3 d = p - c;
  double hu = -1000;
  for (const Blob& b : blobs) {
    const Vec3 r = d - b.offsetMm;
    hu += b.amplitudeHu * std::exp(-dot(r, r) / (2 * b.sigmaMm * b.sigmaMm));
  }
  // A broad soft cloud that reaches the box faces: rays enter through visible material, so
  // where the first sample sits (the start offset) changes the image.
  const Vec3 cloud = d - Vec3{4, -3, 2};
  hu += 900 * std::exp(-dot(cloud, cloud) / (2 * 30.0 * 30.0));
  const double shellRadiusMm = 15.0, shellSigmaMm = 1.6;
  const double dr = norm(d) - shellRadiusMm;
  hu += 600 * std::exp(-dr * dr / (2 * shellSigmaMm * shellSigmaMm));
  return hu;
}

std::shared_ptr<io::Volume> smoothVolume(const core::Grid& grid, const io::Rescale& rescale) {
  auto v = std::make_shared<io::Volume>();
  core::Grid& g = v->grid;
  g = grid;
  g.originLps = {0, 0, 0};  // so that centreLps() below is the centre relative to the origin
  g.originLps = core::Vec3{0, 0, 0} - g.centreLps();
  v->type = core::VoxelType::Int16;
  v->rescale = rescale;
  v->modality = "CT";
  v->int16Voxels.resize(static_cast<size_t>(v->voxelCount()));
  size_t n = 0;
  for (int64_t k = 0; k < g.dims[2]; ++k)
    for (int64_t j = 0; j < g.dims[1]; ++j)
      for (int64_t i = 0; i < g.dims[0]; ++i) {
        const core::Vec3 p = g.indexToLps(double(i), double(j), double(k));
        v->int16Voxels[n++] = static_cast<int16_t>(std::lround((smoothFieldHu(p, {0, 0, 0}) - rescale.intercept) / rescale.slope));
      }
  return v;
}

}  // namespace consistency
