// Sampling a phantom on a voxel grid, as a scanner's reconstruction would.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "phantom/model.h"

namespace phantom {

// world(i,j,k) = originLps + direction * (spacingMm .* (i,j,k)); direction is row-major,
// its columns are the LPS directions of the i, j, k axes (same convention as io::Geometry).
struct Grid {
  std::array<int, 3> dims{1, 1, 1};
  Vec3 spacingMm{1, 1, 1};
  Vec3 originLps;
  Mat3 direction = picking::kIdentity3;

  // Continuous indices are allowed (voxel centres sit at integers).
  Vec3 worldLps(double i, double j, double k) const {
    return originLps + mul(direction, {spacingMm.x * i, spacingMm.y * j, spacingMm.z * k});
  }
  int64_t voxelCount() const { return int64_t{dims[0]} * dims[1] * dims[2]; }
};

enum class SampleType { Int16, Float32 };

struct VoxelizeOptions {
  SampleType type = SampleType::Int16;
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
  Grid grid;
  SampleType type = SampleType::Int16;
  std::vector<int16_t> int16Voxels;  // when type == Int16
  std::vector<float> floatVoxels;    // when type == Float32

  double at(int i, int j, int k) const {
    const int64_t n = i + int64_t{grid.dims[0]} * (j + int64_t{grid.dims[1]} * k);
    return type == SampleType::Int16 ? int16Voxels[n] : floatVoxels[n];
  }
};

// Throws std::invalid_argument for empty dims, non-positive spacing or supersample < 1.
Voxels voxelize(const Phantom& phantom, const Grid& grid, const VoxelizeOptions& options = {});

// The noise added to voxel `index`: a standard normal deviate from a counter-based
// generator (splitmix64 + Box-Muller), so any voxel's noise is reproducible on its own.
double gaussianNoise(uint64_t seed, uint64_t index);

}  // namespace phantom
