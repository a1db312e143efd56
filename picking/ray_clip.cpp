#include "picking/ray_clip.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace picking {

IndexFrame indexFrame(const VolumeView& volume) {
  IndexFrame f;
  const core::Mat4 m = volume.grid.indexToLpsMatrix();
  f.originLps = volume.grid.originLps;
  const Mat3 indexStepLps{m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]};
  f.valid = inverse(indexStepLps, f.worldToIndex);
  return f;
}

namespace {

// Narrows [t0, t1] to the parameters where lo <= o + t d <= hi. A ray parallel to the
// slab (d == 0) keeps everything when it lies inside it, boundary included.
bool clipSlab(double o, double d, double lo, double hi, double& t0, double& t1) {
  if (d == 0) return o >= lo && o <= hi;
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

}  // namespace

std::optional<RaySegment> clipRay(const Scene& scene, const IndexFrame& frame, const Ray& ray) {
  const VolumeView& vol = scene.volume;
  const double len = norm(ray.direction);
  if (!frame.valid || !(len > 0) || !std::isfinite(len) || vol.voxels == nullptr) return std::nullopt;
  for (int a = 0; a < 3; ++a)
    if (vol.grid.dims[a] < 1 || !std::isfinite(ray.originLps[a])) return std::nullopt;

  RaySegment seg{ray.originLps, (1.0 / len) * ray.direction, 0, 0};
  const Vec3 o = worldToIndex(frame, seg.originLps);
  const Vec3 d = mul(frame.worldToIndex, seg.unitDirection);  // index units per mm
  const bool cpu = scene.renderer == Renderer::Cpu;
  // The CPU ray caster starts at the near plane and clips its ray to the box shrunk by 0.01
  // voxel (vtkFixedPointVolumeRayCastMapper::ClipRayAgainstVolume).
  const double inset = cpu ? 0.01 : 0.0;
  double t0 = cpu ? std::max(0.0, ray.gridAnchorS) : 0.0, t1 = std::numeric_limits<double>::infinity();
  double gridStart = 0.0, gridEnd = t1;  // the same without cropping
  for (int a = 0; a < 3; ++a) {
    double lo = 0.0, hi = vol.grid.dims[a] - 1.0;
    if (!clipSlab(o[a], d[a], lo, hi, gridStart, gridEnd)) return std::nullopt;
    if (scene.croppingIndex) {
      lo = std::max(lo, (*scene.croppingIndex)[2 * a]);
      hi = std::min(hi, (*scene.croppingIndex)[2 * a + 1]);
    }
    if (cpu && hi - lo > 2 * inset) {
      lo += inset;
      hi -= inset;
    }
    if (!(lo <= hi) || !clipSlab(o[a], d[a], lo, hi, t0, t1)) return std::nullopt;
  }
  const double tBoxExit = t1;
  for (const ClipPlane& plane : scene.clipPlanes) {
    // Keep dot(p - point, n) >= 0 along p = origin + t * dir: c0 + t * c1 >= 0.
    const double c0 = dot(seg.originLps - plane.pointLps, plane.normal);
    const double c1 = dot(seg.unitDirection, plane.normal);
    if (c1 == 0) {
      if (!(c0 >= 0)) return std::nullopt;
    } else if (c1 > 0) {
      t0 = std::max(t0, -c0 / c1);
      gridStart = std::max(gridStart, -c0 / c1);
    } else {
      t1 = std::min(t1, -c0 / c1);
    }
    if (!(t0 <= t1)) return std::nullopt;
  }
  seg.sEnter = t0;
  seg.sExit = t1;
  seg.sBoxExit = tBoxExit;
  seg.exitOnClipPlane = !cpu && t1 < tBoxExit;
  seg.sGridStart = cpu ? ray.gridAnchorS : gridStart;
  seg.anchoredGrid = cpu;
  const Vec3 model{d.x * vol.grid.spacingMm.x, d.y * vol.grid.spacingMm.y, d.z * vol.grid.spacingMm.z};
  seg.stepScale = 1.0 / norm(model);
  return seg;
}

}  // namespace picking
