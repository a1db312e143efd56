// The one voxel sample type of a loaded volume, shared by io, picking, phantom and ui.
// Adding a type: one enumerator here, one case in each helper below, then the switches the
// compiler reports (-Wswitch) in the modules that read voxels.
#pragma once
#include <cstddef>
#include <cstdint>

namespace core {

enum class VoxelType { Int16, Float32 };

constexpr std::size_t voxelSize(VoxelType t) {
  switch (t) {
    case VoxelType::Int16:
      return sizeof(int16_t);
    case VoxelType::Float32:
      return sizeof(float);
  }
  return 0;
}

// Lower-case name for JSON and messages ("int16", "float32").
constexpr const char* voxelTypeName(VoxelType t) {
  switch (t) {
    case VoxelType::Int16:
      return "int16";
    case VoxelType::Float32:
      return "float32";
  }
  return "";
}

}  // namespace core
