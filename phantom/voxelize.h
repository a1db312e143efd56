// Sampling a phantom on a voxel grid, as a scanner's reconstruction would.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/grid.h"
#include "core/voxel_type.h"
#include "phantom/model.h"

namespace phantom {

struct VoxelizeOptions {
  core::VoxelType type = core::VoxelType::Int16;
  // Samples per axis per voxel, averaged (1 = the voxel centre only). 2 or 3 smooths edges
  // like a scanner's partial-volume effect, so trilinear sampling varies smoothly.
  int supersample = 1;
  // Additive Gaussian noise (same unit as the values), deterministic for a given seed and
  // independent of the thread count.
  double noiseSigma = 0;
  uint64_t seed = 1;
  int threads = 0;  // 0 = all hardware threads
};

// Voxels x fastest, then y, then z. Int16 values are rounded and clamped to int16.
struct Voxels {
  core::Grid grid;
  core::VoxelType type = core::VoxelType::Int16;
  std::vector<int16_t> int16Voxels;  // when type == Int16
  std::vector<float> floatVoxels;    // when type == Float32

  double at(int i, int j, int k) const {
    const int64_t n = i + int64_t{grid.dims[0]} * (j + int64_t{grid.dims[1]} * k);
    return type == core::VoxelType::Int16 ? int16Voxels[n] : floatVoxels[n];
  }
};

// Throws std::invalid_argument for empty dims, non-positive spacing or supersample < 1.
Voxels voxelize(const Phantom& phantom, const core::Grid& grid, const VoxelizeOptions& options = {});

// The noise added to voxel `index`: a standard normal deviate from a counter-based
// generator (splitmix64 + Box-Muller), so any voxel's noise is reproducible on its own.
double gaussianNoise(uint64_t seed, uint64_t index);

}  // namespace phantom
