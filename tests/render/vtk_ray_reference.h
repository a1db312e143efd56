// An independent model of VTK 9.1's GPU ray caster (vtkOpenGLGPUVolumeRayCastMapper with
// the settings render/dvr_config applies), in double precision, for one pixel ray. It shares no
// sampling or compositing code with picking/: it checks that our reading of VTK's shader is
// right, so that a disagreement between the picker and the image is blamed on the right side.
// The conventions it encodes are documented in docs/wysiwyp-consistency.md.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "picking/ray.h"
#include "picking/scene.h"

namespace consistency {

struct ReferenceOptions {
  // Look opacity up through VTK's 1D table (1024 texels over the data's scalar range,
  // linearly interpolated, opacity-corrected per texel) instead of the exact TF.
  bool lookupTable = true;
  double scalarMin = 0, scalarMax = 1;  // the data's range (needed for the table)
  // The far clipping plane: an empty depth buffer puts the ray's termination point there,
  // and clip planes move that point (it then decides where a clipped ray stops).
  core::Vec3 farPlanePointLps, viewDirection{0, 0, 1};
  // Cropping and clip planes exactly as the mapper holds them (this models VTK given its
  // inputs; render/dvr_config's shader fix makes it apply them in voxel-centred texture space).
  std::optional<std::array<double, 6>> croppingPlanesModel;
  std::vector<picking::ClipPlane> clipPlanesLps;
};

struct ReferenceRay {
  bool drawn = false;      // false: the fragment is discarded (background shows)
  double opacity = 0;      // composite: accumulated alpha; MIP: TF opacity of the maximum
  double maxValue = 0;     // MIP: largest sampled value
  int samples = 0;
};

ReferenceRay simulateVtkRay(const picking::Scene& scene, const picking::Ray& ray,
                            const ReferenceOptions& options);

// Trilinear (or nearest) sample of the scene's voxels at an LPS position, clamped to the
// edge as a 3D texture is.
double sampleVoxels(const picking::Scene& scene, core::Vec3 pLps);

}  // namespace consistency
