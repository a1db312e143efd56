// Reading the volume at LPS points through picking's value sampler (trilinear, the one
// rescale), so reformatted values equal what the picker and the renderer read there. NaN
// outside the voxel-centre box.
#pragma once
#include <functional>

#include "picking/ray_clip.h"
#include "picking/scene.h"

namespace reformat {

class VolumeSampler {
 public:
  // Throws std::invalid_argument for a volume without voxels or with a singular geometry.
  explicit VolumeSampler(const picking::VolumeView& volume);
  double operator()(picking::Vec3 pLps) const { return read_(picking::worldToIndex(frame_, pLps)); }
  // The smallest voxel spacing (mm): the scale of "half a voxel".
  double finestSpacingMm() const { return finest_; }

 private:
  picking::IndexFrame frame_;
  std::function<double(picking::Vec3)> read_;
  double finest_ = 1;
};

}  // namespace reformat
