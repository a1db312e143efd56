// Reproducible random rays through a volume, for the benchmarks (bench/, bench-pick).
#pragma once
#include <cstdint>
#include <vector>

#include "picking/ray.h"
#include "picking/scene.h"

namespace picking {

enum class RayDirections { AxisAligned, Oblique };

// Each ray passes through a uniformly random point of the volume's central half (per
// axis) and starts outside the volume. AxisAligned rays run along a voxel axis (cycling
// i, j, k, both senses); Oblique rays take uniformly random directions.
std::vector<Ray> randomRaysThroughVolume(const VolumeView& volume, int count, RayDirections directions,
                                         uint64_t seed = 1);

}  // namespace picking
