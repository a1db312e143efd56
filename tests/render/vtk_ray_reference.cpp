#include "tests/render/vtk_ray_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace consistency {
namespace {

using core::Mat3;
using core::Vec3;

Mat3 invert(const Mat3& m) {
  const double c0 = m[4] * m[8] - m[5] * m[7], c1 = m[5] * m[6] - m[3] * m[8],
               c2 = m[3] * m[7] - m[4] * m[6];
  const double r = 1.0 / (m[0] * c0 + m[1] * c1 + m[2] * c2);
  return {c0 * r, (m[2] * m[7] - m[1] * m[8]) * r, (m[1] * m[5] - m[2] * m[4]) * r,
          c1 * r, (m[0] * m[8] - m[2] * m[6]) * r, (m[2] * m[3] - m[0] * m[5]) * r,
          c2 * r, (m[1] * m[6] - m[0] * m[7]) * r, (m[0] * m[4] - m[1] * m[3]) * r};
}

double voxel(const picking::VolumeView& v, int i, int j, int k) {
  const int64_t n = i + int64_t(v.grid.dims[0]) * (j + int64_t(v.grid.dims[1]) * k);
  // In data values: the reference applies the TF as given, not in the voxel units both
  // consumers use, so a fractional rescale is checked too.
  return v.rescale.value(v.type == core::VoxelType::Int16 ? static_cast<const int16_t*>(v.voxels)[n]
                                                          : static_cast<const float*>(v.voxels)[n]);
}

// Sample at continuous voxel index (clamp to edge).
double sampleIndex(const picking::Scene& scene, Vec3 idx) {
  const picking::VolumeView& v = scene.volume;
  for (int a = 0; a < 3; ++a) idx[a] = std::clamp(idx[a], 0.0, double(v.grid.dims[a] - 1));
  if (scene.interpolation == picking::Interpolation::Nearest) {
    return voxel(v, int(std::floor(idx.x + 0.5)), int(std::floor(idx.y + 0.5)),
                 int(std::floor(idx.z + 0.5)));
  }
  int i0[3], i1[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    i0[a] = std::min(int(std::floor(idx[a])), int(v.grid.dims[a]) - 1);
    i1[a] = std::min(i0[a] + 1, int(v.grid.dims[a]) - 1);
    f[a] = idx[a] - i0[a];
  }
  double out = 0;
  for (int c = 0; c < 8; ++c) {
    const int i = c & 1 ? i1[0] : i0[0], j = c & 2 ? i1[1] : i0[1], k = c & 4 ? i1[2] : i0[2];
    const double w = (c & 1 ? f[0] : 1 - f[0]) * (c & 2 ? f[1] : 1 - f[1]) * (c & 4 ? f[2] : 1 - f[2]);
    out += w * voxel(v, i, j, k);
  }
  return out;
}

// Opacity as the shader reads it: exact TF, or VTK's corrected 1024-texel table.
struct OpacityLookup {
  const picking::Scene& scene;
  const ReferenceOptions& options;
  double exponent;  // h/u for composite, 1 (no correction) for MIP
  bool correct;
  static constexpr int kWidth = 1024;
  double texel(int t) const {
    const double x = options.scalarMin + (options.scalarMax - options.scalarMin) * t / (kWidth - 1);
    return corrected(scene.tf.scalarOpacity(x));
  }
  double corrected(double a) const {
    return correct && a > 0.0001 ? 1.0 - std::pow(1.0 - a, exponent) : a;
  }
  double operator()(double value) const {
    if (!options.lookupTable) return corrected(scene.tf.scalarOpacity(value));
    const double range = options.scalarMax - options.scalarMin;
    const double s = range > 0 ? (value - options.scalarMin) / range : 0.0;
    const double u = std::clamp(s * kWidth - 0.5, 0.0, double(kWidth - 1));
    const int t0 = std::min(int(u), kWidth - 2);
    const double w = u - t0;
    return (1 - w) * texel(t0) + w * texel(t0 + 1);
  }
};

}  // namespace

double sampleVoxels(const picking::Scene& scene, Vec3 pLps) {
  const picking::VolumeView& v = scene.volume;
  const Vec3 model = core::mul(invert(v.grid.direction), pLps - v.grid.originLps);
  return sampleIndex(scene, {model.x / v.grid.spacingMm.x, model.y / v.grid.spacingMm.y,
                             model.z / v.grid.spacingMm.z});
}

ReferenceRay simulateVtkRay(const picking::Scene& scene, const picking::Ray& ray,
                            const ReferenceOptions& options) {
  const picking::VolumeView& v = scene.volume;
  const Mat3 toModel = invert(v.grid.direction);
  // VTK marches in the dataset's model space (spacing .* index, before the UserMatrix), with
  // the ray direction normalised there; sample distance is a length in that space.
  const Vec3 q0 = core::mul(toModel, ray.originLps - v.grid.originLps);
  const Vec3 u = core::normalized(core::mul(toModel, ray.direction));
  const double h = scene.sampleDistanceMm;
  const double inf = std::numeric_limits<double>::infinity();

  // Proxy box = point-data bounds [0, (n-1) * spacing].
  double tEnter = -inf, tExit = inf;
  for (int a = 0; a < 3; ++a) {
    const double hi = (v.grid.dims[a] - 1) * v.grid.spacingMm[a];
    if (std::abs(u[a]) < 1e-15) {
      if (q0[a] < 0 || q0[a] > hi) return {};
      continue;
    }
    double t0 = (0 - q0[a]) / u[a], t1 = (hi - q0[a]) / u[a];
    if (t0 > t1) std::swap(t0, t1);
    tEnter = std::max(tEnter, t0);
    tExit = std::min(tExit, t1);
  }
  if (!(tExit >= tEnter) || tExit < 0) return {};
  tEnter = std::max(tEnter, 0.0);

  // The shader works in texture coordinates: voxel centres at (i + 0.5) / n ("adjusted").
  const auto texOf = [&](Vec3 q) {
    Vec3 t;
    for (int a = 0; a < 3; ++a) t[a] = (q[a] / v.grid.spacingMm[a] + 0.5) / v.grid.dims[a];
    return t;
  };
  // Cropping and clip planes go through the same voxel-centred mapping (the shader fix in
  // render/dvr_config; stock VTK 9.1 uses the point-bounds matrix there).
  const auto datasetOfTex = [&](Vec3 t) {
    Vec3 q;
    for (int a = 0; a < 3; ++a) q[a] = (t[a] * v.grid.dims[a] - 0.5) * v.grid.spacingMm[a];
    return q;
  };
  Vec3 texMin, texMax;
  for (int a = 0; a < 3; ++a) {
    texMin[a] = 0.5 / v.grid.dims[a];
    texMax[a] = (v.grid.dims[a] - 0.5) / v.grid.dims[a];
  }
  const Vec3 stepTex = texOf(h * u) - texOf({0, 0, 0});
  const Vec3 rayOrigin = texOf(q0 + tEnter * u) + stepTex;  // un-jittered: one full step in
  Vec3 dataPos = rayOrigin;
  // Termination point: where the ray meets the far clipping plane (depth buffer = 1).
  const Vec3 dirWorld = core::mul(v.grid.direction, u);
  const double tFar = dot(options.farPlanePointLps - (v.grid.originLps + core::mul(v.grid.direction, q0)),
                          options.viewDirection) / dot(dirWorld, options.viewDirection);
  Vec3 stopTex = texOf(q0 + tFar * u);

  // Clip planes (world), as AdjustSampleRangeForClipping: keep dot(p - c, n) >= 0.
  if (!options.clipPlanesLps.empty()) {
    const auto objOf = [&](Vec3 t) { return v.grid.originLps + core::mul(v.grid.direction, datasetOfTex(t)); };
    const auto texOfObj = [&](Vec3 w) { return texOf(core::mul(toModel, w - v.grid.originLps)); };
    const Vec3 rayDirObj = core::normalized(core::mul(v.grid.direction, u));
    Vec3 startObj = objOf(rayOrigin - stepTex), stopObj = objOf(stopTex);
    for (const picking::ClipPlane& cp : options.clipPlanesLps) {
      const Vec3 n = core::normalized(cp.normal);
      const double startDistance = dot(n, cp.pointLps - startObj);
      const double stopDistance = dot(n, cp.pointLps - stopObj);
      if (startDistance > 0 && stopDistance > 0) return {};
      const double rayDotNormal = dot(rayDirObj, n);
      if (rayDotNormal > 0 && startDistance > 0) {
        startObj = startObj + (startDistance / rayDotNormal) * rayDirObj;
        dataPos = texOfObj(startObj) + stepTex;
      }
      if (!(rayDotNormal > 0) && stopDistance > 0) {
        stopObj = stopObj + (stopDistance / rayDotNormal) * rayDirObj;
        stopTex = texOfObj(stopObj);
      }
    }
    for (int a = 0; a < 3; ++a)
      if (dataPos[a] > texMax[a] || dataPos[a] < texMin[a]) return {};
  }
  const double stepsToStop = norm(stopTex - dataPos) / norm(stepTex);

  Vec3 cropMin, cropMax;
  if (options.croppingPlanesModel) {
    const auto& c = *options.croppingPlanesModel;
    cropMin = texOf({c[0], c[2], c[4]});
    cropMax = texOf({c[1], c[3], c[5]});
  }

  ReferenceRay out;
  out.drawn = true;
  const bool mip = scene.blend == picking::BlendMode::MaximumIntensity;
  const OpacityLookup opacity{scene, options, h / scene.tf.opacityUnitDistanceMm, !mip};
  // Gradient opacity as computeGradient + computeLighting: central differences one voxel
  // either side, each axis scaled by avgSpacing / spacing, clamped to a quarter of the scalar
  // range, multiplied onto the corrected scalar opacity.
  const bool useGradient = scene.gradientOpacity && !scene.tf.gradientOpacity.points.empty();
  const double avgSpacing = (v.grid.spacingMm.x + v.grid.spacingMm.y + v.grid.spacingMm.z) / 3.0;
  const auto gradientOpacity = [&](Vec3 pos) {
    if (!useGradient) return 1.0;
    const Vec3 idx{pos.x * v.grid.dims[0] - 0.5, pos.y * v.grid.dims[1] - 0.5, pos.z * v.grid.dims[2] - 0.5};
    double sum = 0;
    for (int a = 0; a < 3; ++a) {
      Vec3 lo = idx, hi = idx;
      lo[a] -= 1;
      hi[a] += 1;
      const double g = (sampleIndex(scene, hi) - sampleIndex(scene, lo)) * avgSpacing / (2 * v.grid.spacingMm[a]);
      sum += g * g;
    }
    const double magnitude = std::min(std::sqrt(sum), 0.25 * (options.scalarMax - options.scalarMin));
    return scene.tf.gradientOpacity(magnitude);
  };
  double A = 0;
  bool first = true;
  for (int k = 0;; ++k) {
    const Vec3 pos = dataPos + double(k) * stepTex;
    bool skip = false;
    if (options.croppingPlanesModel)
      for (int a = 0; a < 3; ++a)
        if (!(pos[a] >= cropMin[a] && pos[a] < cropMax[a])) skip = true;
    const Vec3 index{pos.x * v.grid.dims[0] - 0.5, pos.y * v.grid.dims[1] - 0.5, pos.z * v.grid.dims[2] - 0.5};
    // Scissors: the shader's per-sample test (render/scissors_shader) at the sample's LPS point.
    if (!skip && !scene.scissors.empty() && picking::cutAway(scene.scissors, v.grid.indexToLps(index))) skip = true;
    if (!skip) {
      const double value = sampleIndex(scene, index);
      ++out.samples;
      if (mip) {
        if (first || value > out.maxValue) out.maxValue = value;
        first = false;
      } else {
        A += (1 - A) * opacity(value) * gradientOpacity(pos);
      }
    }
    // Advance, then VTK's termination tests: left the box, saturated, reached the stop.
    const Vec3 next = pos + stepTex;
    bool outside = false;
    for (int a = 0; a < 3; ++a)
      if ((stepTex[a] > 0 && next[a] > texMax[a]) || (stepTex[a] < 0 && next[a] < texMin[a])) outside = true;
    if (outside) break;
    if (!mip && A > 1.0 - 1.0 / 255.0) break;
    if (k >= stepsToStop) break;
  }
  out.opacity = mip ? (out.samples > 0 ? opacity(out.maxValue) : opacity(options.scalarMin)) : A;
  return out;
}

}  // namespace consistency
