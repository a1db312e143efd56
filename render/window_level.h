// CT window/level presets and a default window/level derived from the data.
#pragma once
#include <string>
#include <vector>

#include "picking/rescale.h"

namespace io {
struct Volume;
}

namespace render {

// Display mapping: values in [level - window/2, level + window/2] map to black..white.
// Units are the volume's stored rescaled units (HU for CT).
struct WindowLevel {
  double window = 400;
  double level = 40;
};

struct WindowLevelPreset {
  std::string name;  // "brain", "bone", "lung", "abdomen"
  WindowLevel windowLevel;
};

// The same mapping for an image of voxels that map to values through `r` (slope > 0).
inline WindowLevel inVoxelUnits(const WindowLevel& wl, const picking::Rescale& r) {
  return {wl.window / r.slope, r.voxel(wl.level)};
}

// The CT presets in the order of their keyboard shortcuts 1..4 in the MPR panes.
const std::vector<WindowLevelPreset>& ctWindowLevelPresets();

// A window/level that shows the data sensibly: the abdomen (soft tissue) preset for CT,
// otherwise the 1st..99th percentile of the voxel values.
WindowLevel defaultWindowLevel(const io::Volume& volume);

}  // namespace render
