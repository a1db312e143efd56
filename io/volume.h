// A loaded 3D volume in patient coordinates (DICOM LPS, mm). No Qt, no VTK.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/voxel_allocator.h"

namespace io {

enum class VoxelType { Int16, Float32 };

// world(i,j,k) = origin + direction * (spacing .* (i,j,k)). direction is row-major; its
// columns are the LPS directions of the i, j, k axes. With gantry tilt the k column is
// not orthogonal to the slice plane (see docs/io.md for how tilt is handled).
struct Geometry {
  std::array<int64_t, 3> dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::array<double, 3> origin{0, 0, 0};
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

// Voxels x fastest, then y, then z, rescaled (HU for CT): int16 where exact, else float.
struct Volume {
  Geometry geometry;
  VoxelType type = VoxelType::Int16;
  VoxelVector<int16_t> int16Voxels;  // used when type == Int16
  VoxelVector<float> floatVoxels;    // used when type == Float32
  std::string seriesUid, description, modality;
  std::vector<std::string> warnings;

  const void* data() const {
    return type == VoxelType::Int16 ? static_cast<const void*>(int16Voxels.data())
                                    : static_cast<const void*>(floatVoxels.data());
  }
  int64_t voxelCount() const { return geometry.dims[0] * geometry.dims[1] * geometry.dims[2]; }
};

}  // namespace io
