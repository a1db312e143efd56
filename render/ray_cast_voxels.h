// The voxels VTK's CPU ray caster builds its tables from, read on the caller's thread, for
// the data our tables are bit-equal to VTK 9.1's on (render/ray_cast_tables): one component
// of (unsigned) char or short. Other data gets VTK's own tables.
#pragma once
#include <vtkType.h>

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

// f(const T* voxels) with T the voxels' scalar type.
template <class F>
void visitVoxels(const RayCastVoxels& input, F&& f) {
  switch (input.scalarType) {
    case VTK_UNSIGNED_CHAR: f(static_cast<const unsigned char*>(input.voxels)); break;
    case VTK_CHAR: f(static_cast<const char*>(input.voxels)); break;
    case VTK_UNSIGNED_SHORT: f(static_cast<const unsigned short*>(input.voxels)); break;
    default: f(static_cast<const short*>(input.voxels)); break;
  }
}

}  // namespace render
