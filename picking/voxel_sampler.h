// Reading a voxel buffer at continuous indices, as the renderer's texture does:
// nearest or trilinear, positions clamped to the voxel-centre box [0, dims-1].
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "picking/scene.h"

namespace picking {

template <class T>
struct VoxelSampler {
  const T* voxels = nullptr;
  int dims[3] = {0, 0, 0};
  std::ptrdiff_t stride[3] = {0, 0, 0};  // 0 along an axis with one voxel: neighbours alias

  explicit VoxelSampler(const VolumeView& v) : voxels(static_cast<const T*>(v.voxels)) {
    std::ptrdiff_t s = 1;
    for (int a = 0; a < 3; ++a) {
      dims[a] = static_cast<int>(v.grid.dims[a]);
      stride[a] = dims[a] > 1 ? s : 0;
      s *= dims[a];
    }
  }

  // Cell origin and fraction along one axis; x clamped into [0, dims-1].
  void cell(int a, double x, std::ptrdiff_t& offset, double& frac) const {
    const double hi = dims[a] - 1;
    x = x > 0 ? (x < hi ? x : hi) : 0.0;  // NaN -> 0
    int i = static_cast<int>(x);
    if (i > dims[a] - 2) i = std::max(0, dims[a] - 2);
    frac = x - i;
    offset = i * stride[a];
    if (stride[a] == 0) frac = 0;
  }

  double linear(double x, double y, double z) const {
    std::ptrdiff_t ox, oy, oz;
    double fx, fy, fz;
    cell(0, x, ox, fx);
    cell(1, y, oy, fy);
    cell(2, z, oz, fz);
    const T* p = voxels + ox + oy + oz;
    const std::ptrdiff_t sx = stride[0], sy = stride[1], sz = stride[2];
    const double c00 = p[0] + fx * (double(p[sx]) - p[0]);
    const double c10 = p[sy] + fx * (double(p[sy + sx]) - p[sy]);
    const double c01 = p[sz] + fx * (double(p[sz + sx]) - p[sz]);
    const double c11 = p[sz + sy] + fx * (double(p[sz + sy + sx]) - p[sz + sy]);
    const double c0 = c00 + fy * (c10 - c00);
    const double c1 = c01 + fy * (c11 - c01);
    return c0 + fz * (c1 - c0);
  }

  // Asks for the cache lines a trilinear read at (x, y, z) will touch: rays cross a large
  // volume obliquely, and without it every sample waits for memory.
  void prefetch(double x, double y, double z) const {
#if defined(__GNUC__)
    std::ptrdiff_t ox, oy, oz;
    double f;
    cell(0, x, ox, f);
    cell(1, y, oy, f);
    cell(2, z, oz, f);
    const T* p = voxels + ox + oy + oz;
    __builtin_prefetch(p);
    __builtin_prefetch(p + stride[1]);
    __builtin_prefetch(p + stride[2]);
    __builtin_prefetch(p + stride[1] + stride[2]);
#else
    (void)x, (void)y, (void)z;
#endif
  }

  double nearest(double x, double y, double z) const {
    std::ptrdiff_t offset = 0;
    const double pos[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) {
      const double hi = dims[a] - 1;
      const double c = pos[a] > 0 ? (pos[a] < hi ? pos[a] : hi) : 0.0;
      offset += static_cast<std::ptrdiff_t>(std::floor(c + 0.5)) * (stride[a] ? stride[a] : 0);
    }
    return voxels[offset];
  }
};

}  // namespace picking
