// Where a plane cuts a volume: the convex polygon of the plane and the box of the voxel
// centres (core::Grid's corners, oblique or sheared), for the MPR plane outlines in the 3D
// view. Standard library only.
#pragma once
#include <vector>

#include "core/grid.h"
#include "core/vec3.h"

namespace render {

// The polygon's vertices in LPS, in order around it (3 to 6 of them); empty when the plane
// misses the box.
std::vector<core::Vec3> planeBoxOutline(const core::Grid& grid, const core::Vec3& pointLps, const core::Vec3& normalLps);

}  // namespace render
