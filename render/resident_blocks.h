// Volumes past GL_MAX_3D_TEXTURE_SIZE drawn from blocks that stay in (GPU) memory.
//
// VTK 9.1's own partitions (vtkOpenGLGPUVolumeRayCastMapper::SetPartitions) keep one texture
// object and refill it with every block on every frame (vtkVolumeTexture streams the blocks):
// under llvmpipe a 512x512x2100 frame took 6.15 s against 1.63 s for 2,000 slices in one
// texture, most of it uploading 1 GiB again. This mapper gives each block its own GPU ray
// caster and texture, uploaded once, and draws them back to front each frame, as
// vtkMultiBlockVolumeMapper does (which cannot be told our sample distances). The blocks split
// the slices only (VTK's split: each block shares its last slice with the next), so each is a
// contiguous run of the voxels and wraps them without a copy; a volume too wide or too tall for
// the limit goes to VTK's streamed partitions instead (render/dvr_config.cpp).
#pragma once
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

#include "render/vtk_volume.h"

namespace render {

class ResidentBlocksMapper : public vtkOpenGLGPUVolumeRayCastMapper {
 public:
  static ResidentBlocksMapper* New();
  vtkTypeMacro(ResidentBlocksMapper, vtkOpenGLGPUVolumeRayCastMapper)

  // `slabs` blocks along the slices (1: this mapper draws `data` itself, as its superclass).
  // The input stays `data.image` (bounds, the scene's settings); the blocks only draw.
  void setBlocks(const VtkVolume& data, int slabs);
  int blockCount() const { return static_cast<int>(blocks_.size()); }

  // Every block with this mapper's settings, farthest first.
  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

 protected:
  ResidentBlocksMapper() = default;
  ~ResidentBlocksMapper() override = default;

 private:
  void copySettingsTo(vtkOpenGLGPUVolumeRayCastMapper& block);

  std::shared_ptr<const io::Volume> voxels_;  // the blocks' arrays point into its voxels
  int slabs_ = 1;  // as last asked: a scene change with the same blocks keeps their textures
  std::vector<vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>> blocks_;

  ResidentBlocksMapper(const ResidentBlocksMapper&) = delete;
  void operator=(const ResidentBlocksMapper&) = delete;
};

}  // namespace render
