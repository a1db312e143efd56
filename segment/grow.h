// Growing the structure a pick (or a seed point) landed on. Standard library only.
//
// 1. The value range: the plateau value m (median of the picked interval's middle half along
//    the ray, or of the 3x3x3 voxels at a seed), the noise sigma (MAD of the 5x5x5 voxels at
//    the seed) and the values beyond the structure's edge along 26 probes from the seed; the
//    range runs from half-way to the darker surroundings to half-way to the brighter ones (the
//    50 % partial-volume edge, so the volume is unbiased), never wider than symmetric about m,
//    and within the transfer function's visible run around m when a TF is given.
// 2. Morphological opening by a ball of `openingRadiusMm` (mm on the anisotropic grid): a
//    voxel is core when every voxel within that radius is in range. The component of core
//    voxels (6-connected) that contains the seed is grown, then dilated back by the same
//    radius within the range. A partial-volume shell (where the picked structure touches a
//    brighter one, values between the plateaus) and a neck narrower than 2 r have no core, so
//    the growth cannot pass through them. Evaluated lazily from the seed: only the structure
//    and its fringe are visited, whatever the volume's size.
// docs/segment.md has the reasoning and the measured accuracy.
#pragma once
#include <atomic>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "core/volume_view.h"
#include "picking/pick.h"
#include "picking/scene.h"
#include "segment/label_map.h"

namespace segment {

struct ValueRange {
  double lo = 0, hi = 0;
};

struct RangeEstimate {
  ValueRange range;
  double plateau = 0;     // m
  double noiseSigma = 0;  // robust sigma at the seed
  double darker = 0, brighter = 0;  // surroundings found by the probes (NaN: none)
};

struct GrowOptions {
  std::optional<ValueRange> range;  // given: used as is; else estimated
  double openingRadiusMm = -1;      // < 0: automatic, max(1.5 mm, largest spacing); 0: no opening
  uint8_t label = 1;                // the label value written
  const picking::TransferFunction* tf = nullptr;  // limits the range to its visible run around m
  // Polled while the structure grows (a grow off the GUI thread, issue 24): once set, the grow
  // stops and throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
};

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

struct GrowResult {
  LabelMap labels;              // `label` where grown, 0 elsewhere
  core::Vec3 seedLps;           // the seed used
  RangeEstimate estimate;       // range is what it grew in
  double openingRadiusMm = 0;   // used (reduced from the request when the structure is thinner)
  int64_t voxels = 0;
  Box box;                      // around the grown voxels
};

// Throws std::invalid_argument when the seed lies outside the volume (more than half a voxel
// beyond the outer voxel centres) and std::runtime_error when its value is outside the range.
RangeEstimate estimateRange(const core::VolumeView& view, const core::Vec3& seedLps,
                            const std::vector<double>& intervalValues = {},
                            const picking::TransferFunction* tf = nullptr);
GrowResult grow(const core::VolumeView& view, const core::Vec3& seedLps, const GrowOptions& options = {});

// From a WYSIWYP hit: seeded at the picked interval's centre, the plateau from the values
// the ray sampled inside the interval, the range limited to the scene's TF.
// Throws std::runtime_error when the pick did not hit.
GrowResult growFromPick(const picking::Scene& scene, const picking::Ray& ray, const picking::PickResult& pick,
                        GrowOptions options = {});

// The values along the ray between s0 and s1 (mm), every half voxel, trilinear.
std::vector<double> valuesAlongRay(const core::VolumeView& view, const picking::Ray& ray, double s0, double s1);

// Continuous index of an LPS point, and whether it lies within half a voxel of the grid.
bool insideGrid(const core::Grid& grid, const core::Vec3& lps, core::Vec3* index = nullptr);

}  // namespace segment
