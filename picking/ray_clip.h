// Clipping a world ray to what the renderer shows: the volume's oriented box (voxel
// centres 0..dims-1, as VTK's point data), the cropping box and the clipping planes.
#pragma once
#include <optional>

#include "picking/ray.h"
#include "picking/scene.h"

namespace picking {

// The volume's world <-> continuous voxel index affine map.
struct IndexFrame {
  Mat3 worldToIndex = kIdentity3;  // index = worldToIndex * (p - originLps)
  Vec3 originLps;
  bool valid = false;              // false: zero/NaN spacing or a singular direction
};
IndexFrame indexFrame(const VolumeView& volume);
inline Vec3 worldToIndex(const IndexFrame& f, Vec3 pLps) { return mul(f.worldToIndex, pLps - f.originLps); }

// A ray clipped to the visible segment: unit direction, s in mm from the ray origin,
// sEnter <= sExit, sEnter >= 0 (a camera inside the volume starts at its own position).
struct RaySegment {
  Vec3 originLps;
  Vec3 unitDirection;
  double sEnter = 0, sExit = 0;
  // Set when a clip plane, not the box or the cropping, ends the segment: VTK's stop test
  // runs after each sample, so it still composites the first sample at or past that plane
  // when it lies inside the box and cropping, i.e. before sBoxExit (tests/consistency).
  bool exitOnClipPlane = false;
  double sBoxExit = 0;
  // Where the renderer's sample grid starts: the box or front clip-plane entry. Cropping
  // does not restart it; VTK only skips the samples outside the cropping box.
  double sGridStart = 0;
  // LPS mm per mm of VTK's model space (spacing .* index) along this ray: VTK measures its
  // sample distance there, so with a non-orthogonal direction matrix (gantry tilt as shear)
  // the samples lie sampleDistance * stepScale apart in LPS. 1 for orthonormal directions.
  double stepScale = 1;
  // CPU ray caster (Renderer::Cpu): the grid is sGridStart + k * step for integer k, with
  // sGridStart the near plane (Ray::gridAnchorS), and the first sample is the first grid
  // point strictly after sEnter; cropping and clip planes clip the segment.
  bool anchoredGrid = false;
  Vec3 at(double s) const { return originLps + s * unitDirection; }
};

// nullopt when the ray misses (or has no direction, or the geometry is degenerate).
std::optional<RaySegment> clipRay(const Scene& scene, const IndexFrame& frame, const Ray& ray);

}  // namespace picking
