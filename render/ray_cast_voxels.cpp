#include "render/ray_cast_voxels.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <algorithm>

namespace render {

bool operator==(const RayCastVoxels& a, const RayCastVoxels& b) {
  return a.voxels == b.voxels && a.scalarType == b.scalarType && std::equal(a.dims, a.dims + 3, b.dims) &&
         std::equal(a.spacing, a.spacing + 3, b.spacing);
}

std::optional<RayCastVoxels> rayCastVoxels(vtkImageData& image) {
  vtkDataArray* scalars = image.GetPointData() ? image.GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() != 1) return std::nullopt;
  const int type = scalars->GetDataType();
  if (type != VTK_UNSIGNED_CHAR && type != VTK_CHAR && type != VTK_UNSIGNED_SHORT && type != VTK_SHORT)
    return std::nullopt;
  RayCastVoxels input;
  input.voxels = scalars->GetVoidPointer(0);
  input.scalarType = type;
  image.GetDimensions(input.dims);
  image.GetSpacing(input.spacing);
  return input;
}

std::optional<RayCastVoxels> rayCastVoxels(const io::Volume& volume) {
  if (volume.type != core::VoxelType::Int16 || !volume.data()) return std::nullopt;  // float: VTK's own
  RayCastVoxels input;
  input.voxels = volume.data();
  input.scalarType = VTK_SHORT;
  for (int a = 0; a < 3; ++a) {
    input.dims[a] = static_cast<int>(volume.grid.dims[size_t(a)]);
    input.spacing[a] = volume.grid.spacingMm[size_t(a)];
  }
  return input;
}

}  // namespace render
