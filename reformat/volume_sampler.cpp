#include "reformat/volume_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "picking/value_sampler.h"

namespace reformat {
namespace {

template <class T>
std::function<double(picking::Vec3)> reader(const picking::VolumeView& v) {
  const picking::ValueSampler<T> values(v);  // stored voxels -> values (HU for CT)
  const double tol = 1e-6;
  return [values, tol](picking::Vec3 x) {
    for (int a = 0; a < 3; ++a)
      if (!(x[a] >= -tol && x[a] <= values.dims()[a] - 1 + tol)) return std::numeric_limits<double>::quiet_NaN();
    return values.linear(x.x, x.y, x.z);
  };
}

}  // namespace

VolumeSampler::VolumeSampler(const picking::VolumeView& volume) : frame_(picking::indexFrame(volume)) {
  if (volume.voxels == nullptr || volume.grid.dims[0] < 1 || volume.grid.dims[1] < 1 || volume.grid.dims[2] < 1)
    throw std::invalid_argument("the volume has no voxels");
  if (!frame_.valid) throw std::invalid_argument("the volume's geometry is singular");
  finest_ = std::min({volume.grid.spacingMm.x, volume.grid.spacingMm.y, volume.grid.spacingMm.z});
  read_ = volume.type == core::VoxelType::Int16 ? reader<int16_t>(volume) : reader<float>(volume);
}

}  // namespace reformat
