// The one scene description that feeds both the renderer (ui/) and the picker.
// Everything that changes what is visible lives here; the picker simulates exactly
// these effects and the renderer is configured from exactly these fields.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/grid.h"
#include "core/volume_view.h"
#include "core/voxel_type.h"
#include "picking/ray.h"
#include "picking/scissors.h"
#include "picking/surface.h"
#include "picking/transfer_function.h"

namespace picking {

using core::VoxelType;

// A non-owning view of voxels (core/volume_view.h).
using VolumeView = core::VolumeView;

enum class Interpolation { Nearest, Linear };
enum class BlendMode { Composite, MaximumIntensity };

// Which of VTK's ray casters draws the scene; the picker simulates that one's sampling
// (docs/picking.md, "Two renderers"): the GPU ray caster (vtkGPUVolumeRayCastMapper) or the
// CPU one (vtkFixedPointVolumeRayCastMapper: sample grid anchored at the near plane, 15-bit
// fixed-point positions, interpolation, opacity tables and compositing, early termination).
enum class Renderer { Gpu, Cpu };

// Keeps the half-space the normal points into: dot(p - pointLps, normal) >= 0.
struct ClipPlane {
  Vec3 pointLps;
  Vec3 normal;
};

struct Scene {
  VolumeView volume;
  TransferFunction tf;
  double sampleDistanceMm = 0.5;  // the renderer's fixed sample distance along the ray
  Interpolation interpolation = Interpolation::Linear;
  BlendMode blend = BlendMode::Composite;
  bool gradientOpacity = false;   // apply tf.gradientOpacity (only if the TF has one)
  // Translucent meshes drawn with the volume and crossed by the same ray (surface.h); the
  // cropping box, clip planes and scissors below cut the volume only.
  std::vector<Surface> surfaces;
  // Cropping box in continuous voxel indices {imin, imax, jmin, jmax, kmin, kmax}.
  std::optional<std::array<double, 6>> croppingIndex;
  std::vector<ClipPlane> clipPlanes;
  // View-extruded polygons cutting the volume away per sample (scissors.h).
  std::vector<ScissorsCut> scissors;
  Renderer renderer = Renderer::Gpu;
  // The stored voxels' {min, max} in voxel units: the CPU ray caster's tables span exactly
  // this range (vtkDataArray::GetRange). Only the CPU model reads it; the picker computes it
  // (one pass over the voxels) when it is absent.
  std::optional<std::array<double, 2>> voxelRange;
};

// Effects of a scene that a renderer cannot draw in a way the picker can follow, as one
// clear sentence each (empty: everything is drawn). The CPU ray caster refuses gradient
// opacity: it quantises gradient magnitudes to 8 bits per voxel over a quarter of the data
// range, which the picker does not simulate (docs/wysiwyp-consistency.md).
std::vector<std::string> refusedEffects(const Scene& scene);

}  // namespace picking
