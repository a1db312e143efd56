// The DVR pipeline configured from the one scene description (picking/scene.h).
//
// The renderer enables only what the scene asks for, and everything that changes what is
// visible comes from the Scene, so the picker (which reads the same Scene) composites what
// is drawn. Fixed choices that the picker relies on: no jittering, no automatic sample
// distance changes, image sample distance 1 (one ray per pixel). See
// docs/wysiwyp-consistency.md for the VTK conventions this matches.
#pragma once
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkSmartPointer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <array>
#include <string>
#include <vector>

#include "picking/scene.h"
#include "render/cpu_ray_caster.h"
#include "render/texture_partitions.h"
#include "render/vtk_volume.h"

namespace render {

struct DvrPipeline {
  // The scene's renderer (picking::Scene::renderer) draws: `mapper` is the GPU ray caster
  // (null while the CPU one draws), `cpuMapper` VTK's CPU ray caster (null while the GPU one
  // draws, without the gradient-magnitude table it never reads: render/cpu_ray_caster.h);
  // active() is the one in use.
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> mapper;
  vtkSmartPointer<CpuRayCaster> cpuMapper;
  picking::Renderer renderer = picking::Renderer::Gpu;
  // What the scene asks for that this renderer does not draw (picking::refusedEffects), one
  // sentence each; the picker refuses the same scene, so callers show these instead.
  std::vector<std::string> refused;
  vtkVolumeMapper* active() const {
    return cpuMapper ? static_cast<vtkVolumeMapper*>(cpuMapper) : static_cast<vtkVolumeMapper*>(mapper);
  }
  vtkSmartPointer<vtkVolumeProperty> property;
  vtkSmartPointer<vtkVolume> volume;  // UserMatrix = M (model -> LPS)
  // The largest 3D texture the drawing context takes; a volume beyond it is drawn in blocks
  // at full resolution (render/texture_partitions.h), which the picker need not know about.
  int max3dTextureSize = kGuaranteed3dTextureSize;
  std::array<int, 3> partitions{1, 1, 1};  // what the mapper was last given
};

// Builds mapper + property + prop for `data` and applies `scene` (see configureDvr), with the
// ray caster scene.renderer names.
DvrPipeline makeDvr(const render::VtkVolume& data, const picking::Scene& scene,
                    int max3dTextureSize = kGuaranteed3dTextureSize);

// Re-applies a changed scene to an existing pipeline (TF edits, cropping, clip planes...);
// a changed scene.renderer swaps the mapper. CPU ray caster: sample distance, image sample
// distance 1 and no automatic adjustment (the still, picked frame), cropping and clip planes
// as for the GPU one; its level of detail while dragging is setInteractiveLod's.

void configureDvr(DvrPipeline& dvr, const render::VtkVolume& data, const picking::Scene& scene);

// While the camera is dragged or a TF / window-level edit runs (on = true; ui/views/dvr_view)
// the CPU ray caster adjusts its image sample distance to the render window's desired update
// rate and samples at twice the distance along the ray (VTK's AutoAdjustSampleDistances /
// InteractiveSampleDistance); off restores the still scene. configureDvr sets the still scene,
// so a caller editing during a drag applies this again after it. The GPU ray caster casts one
// ray per 2x2 pixels instead. Picks read the scene, never this level of detail.
void setInteractiveLod(DvrPipeline& dvr, bool on);

// The TF pieces as VTK functions (colour white where the TF has none).
vtkSmartPointer<vtkVolumeProperty> volumePropertyFor(const picking::Scene& scene);

// VTK 9.1's shader converts cropping and clip planes with the texture<->dataset matrix that
// spans the point bounds, while its samples use voxel-centred texture coordinates, so its
// planes act ~(n-1)/n scaled about the volume's centre (up to half a voxel off near the
// faces) and a clip plane moves the ray start slightly off the ray. This replaces the two
// init blocks with ones that use the voxel-centred matrix (docs/wysiwyp-consistency.md).
// scissors: also the per-sample scissors test (render/scissors_shader.h), which shares the
// shader property's replacements.
void fixVtkPlaneConversion(vtkVolume* volume, bool cropping, bool clipping, bool scissors = false);

}  // namespace render
