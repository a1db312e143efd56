// Analytic phantoms for the segmentation tests: a contrast-like sphere (300 HU) in soft
// tissue (40 HU) touching a bone slab (700 HU), and the same sphere joined to a same-valued
// neighbour by a thin neck; smooth (supersampled partial-volume) edges and noise, on oblique
// anisotropic grids. The truth is the analytic solid at each voxel centre.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>
#include <string>

#include "core/grid.h"
#include "core/volume_view.h"
#include "phantom/model.h"
#include "phantom/voxelize.h"
#include "segment/label_map.h"

namespace segtest {

inline core::Mat3 rotation(core::Vec3 axis, double deg) {
  const core::Vec3 u = core::normalized(axis);
  const double c = std::cos(deg * M_PI / 180), s = std::sin(deg * M_PI / 180), t = 1 - c;
  return {t * u.x * u.x + c,       t * u.x * u.y - s * u.z, t * u.x * u.z + s * u.y,
          t * u.x * u.y + s * u.z, t * u.y * u.y + c,       t * u.y * u.z - s * u.x,
          t * u.x * u.z - s * u.y, t * u.y * u.z + s * u.x, t * u.z * u.z + c};
}

// A grid of the given spacing covering the LPS cube [-half, half]^3 around `centre`, rotated.
inline core::Grid obliqueGrid(core::Vec3 centre, double half, core::Vec3 spacing, double deg) {
  core::Grid g;
  g.spacingMm = spacing;
  g.direction = rotation({1, 2, 3}, deg);
  for (int a = 0; a < 3; ++a) g.dims[a] = int64_t(std::ceil(2 * half / spacing[a])) + 1;
  const core::Vec3 middle{0.5 * double(g.dims[0] - 1) * spacing.x, 0.5 * double(g.dims[1] - 1) * spacing.y,
                          0.5 * double(g.dims[2] - 1) * spacing.z};
  g.originLps = centre - core::mul(g.direction, middle);
  return g;
}

constexpr double kSphereRadius = 10;
const core::Vec3 kSphereCentre{0, 0, 0};

// Sphere touching a bone slab at x = +R (tangent: the shell between them is partial volume).
inline phantom::Phantom sphereTouchingBone() {
  phantom::Phantom p;
  p.backgroundValue = 40;
  p.add(phantom::Sphere{kSphereCentre, kSphereRadius}, 300, "vessel");
  p.add(phantom::Box{{kSphereRadius, -40, -40}, {60, 40, 40}}, 700, "bone");
  return p;
}

// Sphere joined by a 1.4 mm radius neck across 6 mm of soft tissue to a same-valued neighbour.
inline phantom::Phantom sphereWithNeck() {
  phantom::Phantom p;
  p.backgroundValue = 40;
  p.add(phantom::Sphere{kSphereCentre, kSphereRadius}, 300, "vessel");
  p.add(phantom::Sphere{{24, 0, 0}, 8}, 300, "neighbour");
  p.add(phantom::Capsule{{8, 0, 0}, {18, 0, 0}, 1.4}, 300, "neck");
  return p;
}

// A scanner's smooth edges: the supersampled (partial-volume) phantom blurred by a Gaussian
// point-spread of psfMm (per axis, in mm on the grid), then Gaussian noise of noiseSigma HU
// (deterministic). Int16 voxels.
inline phantom::Voxels scannerLike(const phantom::Phantom& p, const core::Grid& g, double psfMm, double noiseSigma,
                                   uint64_t seed = 7) {
  phantom::VoxelizeOptions o;
  o.supersample = 3;
  o.type = core::VoxelType::Float32;
  phantom::Voxels v = phantom::voxelize(p, g, o);
  std::vector<float>& f = v.floatVoxels;
  const int64_t n[3] = {g.dims[0], g.dims[1], g.dims[2]};
  const int64_t stride[3] = {1, n[0], n[0] * n[1]};
  for (int a = 0; a < 3; ++a) {
    const double sv = psfMm / g.spacingMm[a];
    if (sv < 0.1) continue;
    const int64_t half = int64_t(std::ceil(3 * sv));
    std::vector<double> w(size_t(2 * half + 1));
    double sum = 0;
    for (int64_t t = -half; t <= half; ++t) sum += w[size_t(t + half)] = std::exp(-0.5 * double(t * t) / (sv * sv));
    for (double& x : w) x /= sum;
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    std::vector<float> line(size_t(n[a]));
    for (int64_t y = 0; y < n[c]; ++y)
      for (int64_t x = 0; x < n[b]; ++x) {
        const int64_t base = x * stride[b] + y * stride[c];
        for (int64_t t = 0; t < n[a]; ++t) line[size_t(t)] = f[size_t(base + t * stride[a])];
        for (int64_t t = 0; t < n[a]; ++t) {
          double acc = 0;
          for (int64_t u = -half; u <= half; ++u) acc += w[size_t(u + half)] * line[size_t(std::clamp<int64_t>(t + u, 0, n[a] - 1))];
          f[size_t(base + t * stride[a])] = float(acc);
        }
      }
  }
  uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  auto uniform = [&] {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return (double(state >> 11) + 0.5) / 9007199254740992.0;
  };
  v.int16Voxels.resize(f.size());
  for (size_t i = 0; i < f.size(); ++i) {
    const double noise = noiseSigma * std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform());
    v.int16Voxels[i] = int16_t(std::lround(std::clamp(double(f[i]) + noise, -32768.0, 32767.0)));
  }
  v.floatVoxels.clear();
  v.type = core::VoxelType::Int16;
  return v;
}

inline core::VolumeView view(const phantom::Voxels& v) {
  return {v.int16Voxels.data(), core::VoxelType::Int16, core::Rescale{}, v.grid};
}

struct Agreement {
  double dice = 0;
  int64_t truthVoxels = 0, labelVoxels = 0, overlap = 0, takenFromOthers = 0;
};

// The label against the analytic target (its solid at voxel centres), and how many labelled
// voxels lie inside any other named shape (the touching structure, the neighbour, the neck
// outside the target).
inline Agreement agreement(const segment::LabelMap& label, const phantom::Phantom& p, const std::string& target) {
  Agreement a;
  const int t = p.find(target);
  const core::Grid& g = label.grid;
  for (int64_t k = 0; k < g.dims[2]; ++k)
    for (int64_t j = 0; j < g.dims[1]; ++j)
      for (int64_t i = 0; i < g.dims[0]; ++i) {
        const core::Vec3 x = g.indexToLps(double(i), double(j), double(k));
        const bool truth = phantom::contains(p.shapes[size_t(t)].solid, x);
        const bool in = label.voxels[size_t(label.index(i, j, k))] != 0;
        a.truthVoxels += truth;
        a.labelVoxels += in;
        a.overlap += truth && in;
        if (in && !truth) {
          for (size_t s = 0; s < p.shapes.size(); ++s)
            if (int(s) != t && phantom::contains(p.shapes[s].solid, x)) {
              ++a.takenFromOthers;
              break;
            }
        }
      }
  a.dice = 2.0 * double(a.overlap) / double(a.truthVoxels + a.labelVoxels);
  return a;
}

inline double sphereVolumeMm3(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

}  // namespace segtest
