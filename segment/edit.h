// Editing a label: grow/shrink in mm on the anisotropic grid, smoothing, keeping the largest
// island, brush paint and erase. Each works on the box around the label (plus its reach), so
// a 30 ml segment in a 512^3 map costs milliseconds; each returns the voxels it changed.
// Distances are Euclidean in mm along the grid axes (exact distance transform, spacing
// weighted; a gantry-tilt shear is not taken into the metric). Standard library only.
#pragma once
#include <cstdint>

#include "core/vec3.h"
#include "segment/label_map.h"

namespace segment {

// Background voxels within mm of `label` become `label` (other labels are left alone).
int64_t dilate(LabelMap& map, uint8_t label, double mm);
// `label` voxels within mm of a voxel that is not `label` become background.
int64_t erode(LabelMap& map, uint8_t label, double mm);
// Gaussian smoothing (sigma mm) of the label's indicator, kept where it is >= 0.5: rounds
// off corners and noise without moving flat faces; overwrites background only.
int64_t smooth(LabelMap& map, uint8_t label, double sigmaMm);
// Only the largest 6-connected island of `label` stays.
int64_t keepLargestIsland(LabelMap& map, uint8_t label);
// Brush: voxels whose centres lie within radiusMm of centreLps (LPS mm) become `label`
// (paint overwrites background only) or, for erase, `label` voxels become background.
int64_t paintSphere(LabelMap& map, const core::Vec3& centreLps, double radiusMm, uint8_t label);
int64_t eraseSphere(LabelMap& map, const core::Vec3& centreLps, double radiusMm, uint8_t label);

// Squared distances (mm^2) to the nearest `feature` voxel within box, per voxel of the box
// (x fastest); infinity where the box has none.
std::vector<double> squaredDistanceMm2(const std::vector<uint8_t>& feature, const std::array<int64_t, 3>& size,
                                       const core::Vec3& spacingMm);

}  // namespace segment
