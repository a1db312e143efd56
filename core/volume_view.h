// A non-owning view of a volume's voxels: what the picker, the reformat and the renderer's
// scene read. Core types only, so io can hand one out (io::Volume::view) without knowing
// picking, and picking can read one without knowing io.
#pragma once
#include "core/grid.h"
#include "core/rescale.h"
#include "core/voxel_type.h"

namespace core {

// Voxels x fastest, then y, then z, on grid (index <-> LPS; the direction may be
// non-orthogonal: gantry tilt carried as a shear); rescale maps them to values.
struct VolumeView {
  const void* voxels = nullptr;
  VoxelType type = VoxelType::Int16;
  Rescale rescale;
  Grid grid;
};

}  // namespace core
