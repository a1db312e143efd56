#include "render/resident_blocks.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

namespace render {

vtkStandardNewMacro(ResidentBlocksMapper);

void ResidentBlocksMapper::setBlocks(const VtkVolume& data, int slabs) {
  if (slabs < 1) throw std::invalid_argument("block count below 1");
  if (data.volume == voxels_ && slabs == slabs_) return;
  blocks_.clear();
  voxels_ = data.volume;
  slabs_ = slabs;
  if (slabs == 1) return;
  const int* dims = data.image->GetDimensions();
  vtkDataArray* scalars = data.image->GetPointData()->GetScalars();
  const vtkIdType sliceValues = vtkIdType(dims[0]) * dims[1];
  const int cells = (dims[2] - 1 + slabs - 1) / slabs;  // VTK's split of the slices
  double origin[3], spacing[3];
  data.image->GetOrigin(origin);
  data.image->GetSpacing(spacing);
  for (int first = 0; first < dims[2] - 1; first += cells) {
    const int last = std::min(first + cells, dims[2] - 1);
    auto values = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(scalars->GetDataType()));
    values->SetNumberOfComponents(1);
    // save = 1: VTK never frees these voxels; voxels_ keeps them alive as long as the blocks.
    values->SetVoidArray(scalars->GetVoidPointer(vtkIdType(first) * sliceValues), sliceValues * (last - first + 1), 1);
    values->SetName(scalars->GetName());
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(dims[0], dims[1], last - first + 1);
    image->SetSpacing(spacing);
    image->SetOrigin(origin[0], origin[1], origin[2] + first * spacing[2]);
    image->GetPointData()->SetScalars(values);
    auto block = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
    block->SetInputData(image);
    blocks_.push_back(block);
  }
}

void ResidentBlocksMapper::copySettingsTo(vtkOpenGLGPUVolumeRayCastMapper& block) {
  // VTK's setters compare first, so unchanged settings keep the block's shader and texture.
  block.SetBlendMode(GetBlendMode());
  block.SetSampleDistance(GetSampleDistance());
  block.SetImageSampleDistance(GetImageSampleDistance());
  block.SetMinimumImageSampleDistance(GetMinimumImageSampleDistance());
  block.SetMaximumImageSampleDistance(GetMaximumImageSampleDistance());
  block.SetAutoAdjustSampleDistances(GetAutoAdjustSampleDistances());
  block.SetLockSampleDistanceToInputSpacing(GetLockSampleDistanceToInputSpacing());
  block.SetUseJittering(GetUseJittering());
  block.SetUseDepthPass(GetUseDepthPass());
  block.SetCropping(GetCropping());
  block.SetCroppingRegionPlanes(GetCroppingRegionPlanes());
  block.SetCroppingRegionFlags(GetCroppingRegionFlags());
  if (block.GetClippingPlanes() != GetClippingPlanes()) block.SetClippingPlanes(GetClippingPlanes());
}

void ResidentBlocksMapper::Render(vtkRenderer* renderer, vtkVolume* volume) {
  if (blocks_.empty()) {
    Superclass::Render(renderer, volume);
    return;
  }
  // Back to front: the blocks are slabs along one axis, so the distance from the eye to their
  // centres (along the view direction in a parallel projection) orders them.
  vtkCamera* camera = renderer->GetActiveCamera();
  double eye[3], direction[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(direction);
  const bool parallel = camera->GetParallelProjection() != 0;
  vtkMatrix4x4* toWorld = volume->GetMatrix();
  std::vector<double> farness(blocks_.size());
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const double* box = blocks_[b]->GetBounds();
    const double centre[4] = {0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]), 0.5 * (box[4] + box[5]), 1};
    double world[4];
    toWorld->MultiplyPoint(centre, world);
    const double d[3] = {world[0] - eye[0], world[1] - eye[1], world[2] - eye[2]};
    farness[b] = parallel ? d[0] * direction[0] + d[1] * direction[1] + d[2] * direction[2]
                          : d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  }
  std::vector<size_t> order(blocks_.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&farness](size_t a, size_t b) { return farness[a] > farness[b]; });
  TimeToDraw = 0;
  for (size_t b : order) {
    copySettingsTo(*blocks_[b]);
    blocks_[b]->Render(renderer, volume);
    TimeToDraw += blocks_[b]->GetTimeToDraw();
  }
}

void ResidentBlocksMapper::ReleaseGraphicsResources(vtkWindow* window) {
  for (auto& block : blocks_) block->ReleaseGraphicsResources(window);
  Superclass::ReleaseGraphicsResources(window);
}

}  // namespace render
