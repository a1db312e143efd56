// Phantom series for the reslice tests: an analytic body (spheres, a cylinder, a box, a
// smooth shell) on oblique, anisotropic and gantry-tilted grids, written as real DICOM by
// the phantom generator and loaded back through io/.
#pragma once
#include <memory>
#include <string>

#include "io/volume.h"
#include "phantom/voxelize.h"

namespace rendertest {

enum class GridKind { Oblique, Anisotropic, Tilted };
const char* gridName(GridKind kind);

// The grid of each kind, centred near the LPS origin, 40..64 voxels a side.
core::Grid phantomGrid(GridKind kind);

struct PhantomSeries {
  std::string dir;
  std::shared_ptr<io::Volume> volume;
};

// Writes the phantom on that grid (CT, rescale slope 0.5 / intercept -1024 so stored values
// are not HU) into the fresh scratch folder `folder` and loads it.
PhantomSeries writeAndLoadPhantom(GridKind kind, const std::string& folder);

}  // namespace rendertest
