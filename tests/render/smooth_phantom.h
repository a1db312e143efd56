// A smooth CT-like field defined in LPS mm, voxelized onto any grid as an io::Volume.
// Smooth on purpose: rendering and picking are compared per pixel, and a smooth field keeps
// the comparison about sample positions and compositing, not about aliasing at hard edges
// (those show up as silhouettes and are reported separately).
#pragma once
#include <array>
#include <memory>

#include "io/volume.h"
#include "picking/vec3.h"

namespace consistency {

// -1000 HU background plus Gaussian blobs, a soft shell around the centre and a broad
// cloud that is still visible where the volume's box cuts it.
double smoothFieldHu(picking::Vec3 pLps, picking::Vec3 centreLps);

struct GridSpec {
  std::array<int64_t, 3> dims{48, 48, 48};
  std::array<double, 3> spacingMm{1, 1, 1};
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
  picking::Vec3 centreLps{0, 0, 0};  // the grid's centre lands here
};

// int16 voxels sampled from smoothFieldHu at every voxel centre.
std::shared_ptr<io::Volume> smoothVolume(const GridSpec& grid);

}  // namespace consistency
