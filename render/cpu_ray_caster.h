// VTK's CPU ray caster without the gradient-magnitude table it never reads here.
//
// With shading on, vtkFixedPointVolumeRayCastMapper (9.1) builds an encoded normal (2 bytes)
// and a gradient magnitude (1 byte) per voxel before its first frame: 900 MiB beside a
// 600 MiB 512x512x1200 CT. The magnitudes serve gradient opacity only, which the CPU path
// refuses (picking::refusedEffects), so this mapper gives VTK the normals it shades with,
// bit-equal to its own (render/shading_normals.h), and one zero slice standing for every
// slice of magnitudes: the tables cost 1.0x the voxels instead of 1.5x. VTK then sees its
// gradients up to date and builds none; with gradient opacity asked for, or data VTK's
// one-component path does not cover, it builds its own as before.
//
// The normals can be computed ahead, off the GUI thread (prepareNormals, or a job started
// when the volume was loaded: adoptNormals), while the window still sets up; the first
// Render then only waits for what is left of that work.
#pragma once
#include <vtkFixedPointVolumeRayCastMapper.h>

#include <memory>

#include "render/shading_normals.h"

namespace render {

class CpuRayCaster : public vtkFixedPointVolumeRayCastMapper {
 public:
  static CpuRayCaster* New();
  vtkTypeMacro(CpuRayCaster, vtkFixedPointVolumeRayCastMapper)

  // Starts computing the normals of the current input on a worker thread (once per input
  // and modification). The input's voxels must not change until the next Render.
  void prepareNormals();
  // Takes a job started elsewhere for these voxels (ignored when it is for others, or taken).
  void adoptNormals(const std::shared_ptr<ShadingNormalsJob>& job);
  // Installs the normals (waiting for prepareNormals' work) when this frame shades without
  // gradient opacity, then renders as VTK does.
  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  // Whether the tables in use are ours (tests; false before the first shaded frame).
  bool drawsWithOwnNormals() const { return installedFor_ != nullptr && GradientNormal != nullptr; }

 protected:
  CpuRayCaster() = default;
  ~CpuRayCaster() override = default;

 private:
  bool installedFor(vtkImageData* input) const;  // the tables in use were made from it as it is
  bool ownNormalsServe(vtkVolume* volume);
  void installNormals(std::unique_ptr<unsigned short[]> normals);
  void freeGradientTables();

  std::shared_ptr<ShadingNormalsJob> job_;
  vtkImageData* jobFor_ = nullptr;  // the input job_ computes for, at jobTime_
  vtkMTimeType jobTime_ = 0;
  vtkImageData* installedFor_ = nullptr;  // the input the installed tables were made from
  vtkMTimeType installedTime_ = 0;
};

}  // namespace render
