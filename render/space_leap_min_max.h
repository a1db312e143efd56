// The space-leaping min-max volume VTK's CPU ray caster skips empty space with, computed as
// VTK 9.1's vtkVolumeRayCastSpaceLeapingImageFilter does for one component.
//
// Per block of 4x4x4 cells (5x5x5 voxels; neighbouring blocks share a face of voxels) VTK
// keeps the lowest and highest scalar as indices into its transfer-function tables, and a
// third short for the flags it sets from the transfer function. The mapper builds it inside
// its first frame, on the GUI thread: 0.15-0.3 s for a 512x512x300 CT on this machine.
// Computed here ahead, in slabs any thread can take, and handed to the mapper
// (render/cpu_ray_caster), which then only sets the flags. Tests compare with VTK's filter.
#pragma once
#include <memory>

#include "render/ray_cast_voxels.h"

namespace render {

// The table as VTK's filter leaves it before the flags: min, max, 0 per block, x fastest.
struct SpaceLeapTable {
  int dims[3] = {0, 0, 0};  // blocks per axis
  std::unique_ptr<unsigned short[]> values;
};

class SpaceLeapMinMax {
 public:
  explicit SpaceLeapMinMax(const RayCastVoxels& input);

  int slabs() const { return table_.dims[2]; }  // layers of blocks along z: the unit of work
  // The voxels' lowest and highest value in each block of layers [begin, end). Disjoint
  // ranges may be computed on several threads at once.
  void computeSlabs(int begin, int end);
  // Once every layer is computed, the table, once: the indices VTK's colour table maps the
  // values to, with the shift and scale it takes from the data's range
  // (vtkFixedPointVolumeRayCastMapper::UpdateColorTable).
  SpaceLeapTable take();

 private:
  RayCastVoxels input_;
  SpaceLeapTable table_;  // until take: each block's lowest and highest value, offset to unsigned
};

}  // namespace render
