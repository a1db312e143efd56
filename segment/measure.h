// Quantities of one label: what the workstation lists beside the measurements and the CLI
// prints. Standard library only.
#pragma once
#include <cstdint>

#include "core/volume_view.h"
#include "segment/label_map.h"
#include "segment/mesh.h"

namespace segment {

struct Quantities {
  int64_t voxels = 0;
  double volumeMl = 0;         // voxels * voxel volume
  double surfaceMm2 = 0;       // of the closed mesh (labelSurface)
  double meshVolumeMl = 0;     // enclosed by that mesh
  double mean = 0, sd = 0, min = 0, max = 0;  // values (HU) of the label's voxels
  double maxDiameterMm = 0;    // largest distance between two surface points
};

// values: the series the label lies on (same grid); mesh: labelSurface(map, label), or null
// to build it here; within: a box known to hold the whole label (GrowResult::box), else the
// map is scanned for it.
Quantities measure(const LabelMap& map, uint8_t label, const core::VolumeView& values, const Mesh* mesh = nullptr,
                   const Box* within = nullptr);

}  // namespace segment
