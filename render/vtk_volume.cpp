#include "render/vtk_volume.h"

#include <map>
#include <mutex>
#include <stdexcept>

#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>

namespace render {
namespace {

using VolumePtr = std::shared_ptr<const io::Volume>;

// Volumes whose voxels VTK buffers currently point into, by voxel address. VTK calls the
// array's free function when the last buffer sharing the memory (shallow copies included)
// lets go; that drops the reference instead of freeing anything.
struct Lease {
  VolumePtr volume;
  int buffers = 0;
};
std::mutex& leaseMutex() {
  static std::mutex m;
  return m;
}
std::map<const void*, Lease>& leases() {
  static std::map<const void*, Lease> m;
  return m;
}

void releaseVoxels(void* voxels) {
  const std::lock_guard<std::mutex> lock(leaseMutex());
  auto it = leases().find(voxels);
  if (it != leases().end() && --it->second.buffers == 0) leases().erase(it);
}

template <class ArrayT, class T>
vtkSmartPointer<vtkDataArray> shareVoxels(const VolumePtr& volume, const T* voxels, vtkIdType count) {
  {
    const std::lock_guard<std::mutex> lock(leaseMutex());
    Lease& lease = leases()[voxels];
    lease.volume = volume;
    ++lease.buffers;
  }
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetNumberOfComponents(1);
  // VTK must only read these voxels; it never frees them (the free function only ends the lease).
  array->SetVoidArray(const_cast<T*>(voxels), count, 0, ArrayT::VTK_DATA_ARRAY_USER_DEFINED);
  array->SetArrayFreeFunction(releaseVoxels);
  array->SetName("voxels");
  return array;
}

}  // namespace

vtkSmartPointer<vtkMatrix4x4> modelToLpsMatrix(const core::Grid& g) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m->SetElement(r, c, g.direction[3 * r + c]);
    m->SetElement(r, 3, g.originLps[r]);
  }
  return m;
}

VtkVolume wrapVolume(VolumePtr volume) {
  if (!volume || volume->voxelCount() <= 0 || volume->data() == nullptr) {
    throw std::invalid_argument("cannot display an empty volume");
  }
  const core::Grid& g = volume->grid;
  const vtkIdType count = volume->voxelCount();
  vtkSmartPointer<vtkDataArray> scalars =
      volume->type == core::VoxelType::Int16
          ? shareVoxels<vtkShortArray>(volume, volume->int16Voxels.data(), count)
          : shareVoxels<vtkFloatArray>(volume, volume->floatVoxels.data(), count);

  VtkVolume v;
  v.image = vtkSmartPointer<vtkImageData>::New();
  v.image->SetDimensions(static_cast<int>(g.dims[0]), static_cast<int>(g.dims[1]),
                         static_cast<int>(g.dims[2]));
  v.image->SetSpacing(g.spacingMm[0], g.spacingMm[1], g.spacingMm[2]);
  v.image->SetOrigin(0, 0, 0);
  v.image->GetPointData()->SetScalars(scalars);
  v.modelToLps = modelToLpsMatrix(g);
  v.lpsToModel = vtkSmartPointer<vtkMatrix4x4>::New();
  vtkMatrix4x4::Invert(v.modelToLps, v.lpsToModel);
  v.volume = std::move(volume);
  return v;
}

vtkSmartPointer<vtkMatrix4x4> resliceAxesInModel(const VtkVolume& v, core::Vec3 originLps,
                                                 core::Vec3 xAxisLps, core::Vec3 yAxisLps,
                                                 core::Vec3 normalLps) {
  auto lpsAxes = vtkSmartPointer<vtkMatrix4x4>::New();
  const core::Vec3 cols[4] = {xAxisLps, yAxisLps, normalLps, originLps};
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) lpsAxes->SetElement(r, c, cols[c][r]);
    lpsAxes->SetElement(3, c, c == 3 ? 1.0 : 0.0);
  }
  auto axes = vtkSmartPointer<vtkMatrix4x4>::New();
  vtkMatrix4x4::Multiply4x4(v.lpsToModel, lpsAxes, axes);
  return axes;
}

}  // namespace render
