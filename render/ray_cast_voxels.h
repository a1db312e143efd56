// The voxels VTK's CPU ray caster builds its tables from, read on the caller's thread, for
// the data our tables are bit-equal to VTK 9.1's on (render/ray_cast_tables): one component
// of (unsigned) char or short. Other data gets VTK's own tables.
#pragma once
#include <optional>

#include "io/volume.h"

class vtkImageData;

namespace render {

struct RayCastVoxels {
  const void* voxels = nullptr;
  int scalarType = 0;  // VTK_SHORT, ...
  int dims[3] = {0, 0, 0};
  double spacing[3] = {0, 0, 0};
};

bool operator==(const RayCastVoxels& a, const RayCastVoxels& b);

// Nullopt unless the tables are ours for `image`'s point scalars.
std::optional<RayCastVoxels> rayCastVoxels(vtkImageData& image);

// The same for a volume before it is wrapped (render::wrapVolume gives an image with this key).
std::optional<RayCastVoxels> rayCastVoxels(const io::Volume& volume);

}  // namespace render
