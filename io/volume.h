// A loaded 3D volume in patient coordinates (DICOM LPS, mm). No Qt, no VTK.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/grid.h"
#include "core/voxel_type.h"
#include "io/voxel_allocator.h"

namespace io {

using core::VoxelType;

// Voxels x fastest, then y, then z, rescaled (HU for CT): int16 where exact, else float.
// With gantry tilt the grid's k column is not orthogonal to the slice plane (docs/io.md).
struct Volume {
  core::Grid grid;
  VoxelType type = VoxelType::Int16;
  VoxelVector<int16_t> int16Voxels;  // used when type == Int16
  VoxelVector<float> floatVoxels;    // used when type == Float32
  std::string seriesUid, description, modality;
  std::vector<std::string> warnings;

  const void* data() const {
    return type == VoxelType::Int16 ? static_cast<const void*>(int16Voxels.data())
                                    : static_cast<const void*>(floatVoxels.data());
  }
  int64_t voxelCount() const { return grid.voxelCount(); }
};

}  // namespace io
