// A smooth CT-like field defined in LPS mm, voxelized onto any grid as an io::Volume.
// Smooth on purpose: rendering and picking are compared per pixel, and a smooth field keeps
// the comparison about sample positions and compositing, not about aliasing at hard edges
// (those show up as silhouettes and are reported separately).
#pragma once
#include <memory>

#include "core/grid.h"
#include "io/volume.h"

namespace consistency {

// -1000 HU background plus Gaussian blobs, a soft shell around the centre and a broad
// cloud that is still visible where the volume's box cuts it.
double smoothFieldHu(core::Vec3 pLps, core::Vec3 centreLps);

// int16 voxels sampled from smoothFieldHu (centred on the LPS origin) at every voxel centre
// of `grid` (dims, spacing, direction; its origin is moved so that its centre is at 0), stored
// through `rescale` as a scanner stores them: voxel = round((HU - intercept) / slope).
std::shared_ptr<io::Volume> smoothVolume(const core::Grid& grid, const io::Rescale& rescale = {});

}  // namespace consistency
