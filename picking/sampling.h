// Sampling a clipped ray the way the renderer does: fixed sample distance from the entry
// point, nearest or trilinear interpolation, opacity per sample.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "picking/opacity_table.h"
#include "picking/ray_clip.h"
#include "picking/scene.h"

namespace picking {

// THE sample placement, in one place (the consistency tests against VTK's GPU ray caster
// depend on it): samples sit on the grid sGridStart + (kFirstSampleOffsetSteps + k) * h,
// from the first grid point at or after sEnter (a cropping entry) to sExit (plus a
// rounding tolerance; see RaySegment::exitOnClipPlane). The offset is one full step:
// VTK 9.1 without jittering adds one step to the box (or clip-plane) entry before its
// first sample (g_rayOrigin += g_dirStep), measured in tests/consistency (offset 0 makes
// the picker ~1-4/255 too bright everywhere; docs/wysiwyp-consistency.md). The last,
// partial step is not shortened: every sample composites one full step's corrected opacity.
constexpr double kFirstSampleOffsetSteps = 1.0;
int sampleCount(const RaySegment& segment, double stepMm);
// stepMm is the scene's sample distance; along the ray the grid is stepMm * stepScale apart.
inline double firstSampleS(const RaySegment& segment, double sampleDistanceMm) {
  const double stepMm = sampleDistanceMm * segment.stepScale;
  if (segment.anchoredGrid)  // CPU ray caster: 1 + int(distance / step) steps from the near plane
    return segment.sGridStart +
           (std::floor(std::max(0.0, segment.sEnter - segment.sGridStart) / stepMm) + 1.0) * stepMm;
  const double k0 = std::ceil((segment.sEnter - segment.sGridStart) / stepMm - kFirstSampleOffsetSteps - 1e-9);
  return segment.sGridStart + (kFirstSampleOffsetSteps + std::max(k0, 0.0)) * stepMm;
}
inline double sampleS(const RaySegment& segment, double sampleDistanceMm, int k) {
  return firstSampleS(segment, sampleDistanceMm) + k * sampleDistanceMm * segment.stepScale;
}

// What the picker needs to classify samples, prepared once per scene.
struct SampleClassifier {
  SampleClassifier() = default;
  explicit SampleClassifier(const Scene& scene);
  double stepMm = 0.5;
  double stepOverUnit = 0.5;
  OpacityTable correctedOpacity;  // scalar opacity in voxel units, corrected for the step
  PiecewiseLinear gradientOpacity;  // in voxel units
  bool useGradientOpacity = false;
  bool maximumIntensity = false;
  // CPU ray caster (Renderer::Cpu): the 15-bit opacity table over the voxels' range and how a
  // voxel becomes an index into it: index = scale * (voxel + shift), as
  // vtkFixedPointVolumeRayCastMapper::UpdateColorTable builds them.
  bool fixedPoint = false;
  float tableShift = 0, tableScale = 1;
  std::vector<unsigned short> opacity15;  // corrected for the step unless maximumIntensity
};

struct RaySamples {
  std::vector<double> value;    // interpolated data value (rescaled); NaN where it is not finite
  std::vector<double> opacity;  // corrected per-sample opacity (empty for maximum intensity)
  std::vector<unsigned short> opacity15;  // CPU ray caster: the 15-bit table entry per sample
};

// Fills out (resized, not reallocated when capacity suffices) for n = sampleCount() samples.
void sampleRay(const Scene& scene, const IndexFrame& frame, const SampleClassifier& classifier,
               const RaySegment& segment, RaySamples& out);

// Reads the same voxels as sampleRay with the same interpolation but classifies and
// composites nothing: the memory-bound floor the benchmarks compare against.
double touchRay(const Scene& scene, const IndexFrame& frame, const RaySegment& segment);

}  // namespace picking
