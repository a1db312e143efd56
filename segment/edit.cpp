#include "segment/edit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace segment {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Felzenszwalb and Huttenlocher's lower envelope of parabolas, one line, spacing s.
void distance1d(const double* f, double* d, int64_t n, double s, std::vector<int64_t>& v, std::vector<double>& z) {
  v.assign(size_t(n), 0);
  z.assign(size_t(n) + 1, 0);
  const double s2 = s * s;
  auto meet = [&](int64_t q, int64_t p) {
    return ((f[q] + s2 * double(q) * double(q)) - (f[p] + s2 * double(p) * double(p))) / (2 * s2 * double(q - p));
  };
  int64_t k = -1;
  for (int64_t q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    double x = meet(q, v[size_t(k)]);
    while (x <= z[size_t(k)]) {  // z[0] is -inf: k stays >= 0
      --k;
      x = meet(q, v[size_t(k)]);
    }
    ++k;
    v[size_t(k)] = q;
    z[size_t(k)] = x;
    z[size_t(k) + 1] = kInf;
  }
  if (k < 0) {
    std::fill(d, d + n, kInf);
    return;
  }
  int64_t j = 0;
  for (int64_t q = 0; q < n; ++q) {
    while (z[size_t(j) + 1] < double(q)) ++j;
    const int64_t p = v[size_t(j)];
    d[q] = s2 * double(q - p) * double(q - p) + f[p];
  }
}

struct Region {
  Box box;
  std::array<int64_t, 3> size;
  int64_t count() const { return size[0] * size[1] * size[2]; }
  int64_t global(const LabelMap& m, int64_t i, int64_t j, int64_t k) const {
    return m.index(box.lo[0] + i, box.lo[1] + j, box.lo[2] + k);
  }
};

Region regionAround(const LabelMap& map, uint8_t label, double mm) {
  Region r;
  const Box b = boundingBox(map, label);
  std::array<int64_t, 3> margin;
  const double s[3] = {map.grid.spacingMm.x, map.grid.spacingMm.y, map.grid.spacingMm.z};
  for (int a = 0; a < 3; ++a) margin[a] = int64_t(std::ceil(mm / s[a])) + 1;
  r.box = b.empty() ? b : grownBox(b, margin, map.grid.dims);
  for (int a = 0; a < 3; ++a) r.size[a] = std::max<int64_t>(0, r.box.hi[a] - r.box.lo[a]);
  return r;
}

}  // namespace

std::vector<double> squaredDistanceMm2(const std::vector<uint8_t>& feature, const std::array<int64_t, 3>& size,
                                       const core::Vec3& sp) {
  const int64_t n = size[0] * size[1] * size[2];
  std::vector<double> d(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) d[size_t(i)] = feature[size_t(i)] ? 0.0 : kInf;
  std::vector<double> line, out;
  std::vector<int64_t> v;
  std::vector<double> z;
  const int64_t stride[3] = {1, size[0], size[0] * size[1]};
  const double s[3] = {sp.x, sp.y, sp.z};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    line.resize(size_t(size[a]));
    out.resize(size_t(size[a]));
    for (int64_t y = 0; y < size[c]; ++y)
      for (int64_t x = 0; x < size[b]; ++x) {
        const int64_t base = x * stride[b] + y * stride[c];
        for (int64_t t = 0; t < size[a]; ++t) line[size_t(t)] = d[size_t(base + t * stride[a])];
        distance1d(line.data(), out.data(), size[a], s[a], v, z);
        for (int64_t t = 0; t < size[a]; ++t) d[size_t(base + t * stride[a])] = out[size_t(t)];
      }
  }
  return d;
}

int64_t dilate(LabelMap& map, uint8_t label, double mm) {
  if (!(mm > 0) || label == 0) return 0;
  const Region r = regionAround(map, label, mm);
  if (r.box.empty()) return 0;
  std::vector<uint8_t> f(size_t(r.count()));
  for (int64_t k = 0, n = 0; k < r.size[2]; ++k)
    for (int64_t j = 0; j < r.size[1]; ++j)
      for (int64_t i = 0; i < r.size[0]; ++i, ++n) f[size_t(n)] = map.voxels[size_t(r.global(map, i, j, k))] == label;
  const std::vector<double> d = squaredDistanceMm2(f, r.size, map.grid.spacingMm);
  int64_t changed = 0;
  const double limit = mm * mm * (1 + 1e-9);
  for (int64_t k = 0, n = 0; k < r.size[2]; ++k)
    for (int64_t j = 0; j < r.size[1]; ++j)
      for (int64_t i = 0; i < r.size[0]; ++i, ++n) {
        uint8_t& v = map.voxels[size_t(r.global(map, i, j, k))];
        if (v == 0 && d[size_t(n)] <= limit) {
          v = label;
          ++changed;
        }
      }
  return changed;
}

int64_t erode(LabelMap& map, uint8_t label, double mm) {
  if (!(mm > 0) || label == 0) return 0;
  const Region r = regionAround(map, label, 0);  // one voxel of margin: background around it
  if (r.box.empty()) return 0;
  std::vector<uint8_t> f(size_t(r.count()));
  for (int64_t k = 0, n = 0; k < r.size[2]; ++k)
    for (int64_t j = 0; j < r.size[1]; ++j)
      for (int64_t i = 0; i < r.size[0]; ++i, ++n) f[size_t(n)] = map.voxels[size_t(r.global(map, i, j, k))] != label;
  const std::vector<double> d = squaredDistanceMm2(f, r.size, map.grid.spacingMm);
  int64_t changed = 0;
  const double limit = mm * mm * (1 + 1e-9);
  for (int64_t k = 0, n = 0; k < r.size[2]; ++k)
    for (int64_t j = 0; j < r.size[1]; ++j)
      for (int64_t i = 0; i < r.size[0]; ++i, ++n) {
        uint8_t& v = map.voxels[size_t(r.global(map, i, j, k))];
        if (v == label && d[size_t(n)] <= limit) {
          v = 0;
          ++changed;
        }
      }
  return changed;
}

int64_t smooth(LabelMap& map, uint8_t label, double sigmaMm) {
  if (!(sigmaMm > 0) || label == 0) return 0;
  const Region r = regionAround(map, label, 3 * sigmaMm);
  if (r.box.empty()) return 0;
  std::vector<double> f(size_t(r.count()));
  for (int64_t k = 0, n = 0; k < r.size[2]; ++k)
    for (int64_t j = 0; j < r.size[1]; ++j)
      for (int64_t i = 0; i < r.size[0]; ++i, ++n) f[size_t(n)] = map.voxels[size_t(r.global(map, i, j, k))] == label;
  const int64_t stride[3] = {1, r.size[0], r.size[0] * r.size[1]};
  const double s[3] = {map.grid.spacingMm.x, map.grid.spacingMm.y, map.grid.spacingMm.z};
  std::vector<double> line;
  for (int a = 0; a < 3; ++a) {
    const double sigmaVoxels = sigmaMm / s[a];
    if (sigmaVoxels < 0.2) continue;  // narrower than a fifth of a voxel: nothing to blur
    const int64_t half = int64_t(std::ceil(3 * sigmaVoxels));
    std::vector<double> w(size_t(2 * half + 1));
    double sum = 0;
    for (int64_t t = -half; t <= half; ++t) sum += w[size_t(t + half)] = std::exp(-0.5 * t * t / (sigmaVoxels * sigmaVoxels));
    for (double& x : w) x /= sum;
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    line.resize(size_t(r.size[a]));
    for (int64_t y = 0; y < r.size[c]; ++y)
      for (int64_t x = 0; x < r.size[b]; ++x) {
        const int64_t base = x * stride[b] + y * stride[c];
        for (int64_t t = 0; t < r.size[a]; ++t) line[size_t(t)] = f[size_t(base + t * stride[a])];
        for (int64_t t = 0; t < r.size[a]; ++t) {
          double acc = 0;
          for (int64_t u = -half; u <= half; ++u) {
            const int64_t q = t + u;
            if (q >= 0 && q < r.size[a]) acc += w[size_t(u + half)] * line[size_t(q)];
          }
          f[size_t(base + t * stride[a])] = acc;
        }
      }
  }
  int64_t changed = 0;
  for (int64_t k = 0, n = 0; k < r.size[2]; ++k)
    for (int64_t j = 0; j < r.size[1]; ++j)
      for (int64_t i = 0; i < r.size[0]; ++i, ++n) {
        uint8_t& v = map.voxels[size_t(r.global(map, i, j, k))];
        const bool in = f[size_t(n)] >= 0.5;
        if (in && v == 0) {
          v = label;
          ++changed;
        } else if (!in && v == label) {
          v = 0;
          ++changed;
        }
      }
  return changed;
}

int64_t keepLargestIsland(LabelMap& map, uint8_t label) {
  const Region r = regionAround(map, label, 0);
  if (r.box.empty() || label == 0) return 0;
  std::vector<int32_t> island(size_t(r.count()), 0);
  std::vector<int64_t> sizes{0}, queue;
  const int64_t sx = r.size[0], sxy = r.size[0] * r.size[1];
  auto isLabel = [&](int64_t n) {
    const int64_t k = n / sxy, j = (n % sxy) / sx, i = n % sx;
    return map.voxels[size_t(r.global(map, i, j, k))] == label;
  };
  for (int64_t n0 = 0; n0 < r.count(); ++n0) {
    if (island[size_t(n0)] || !isLabel(n0)) continue;
    const int32_t id = int32_t(sizes.size());
    sizes.push_back(0);
    queue.assign(1, n0);
    island[size_t(n0)] = id;
    while (!queue.empty()) {
      const int64_t n = queue.back();
      queue.pop_back();
      ++sizes.back();
      const int64_t k = n / sxy, j = (n % sxy) / sx, i = n % sx;
      const int64_t nb[6][4] = {{i - 1, j, k, n - 1},     {i + 1, j, k, n + 1},     {i, j - 1, k, n - sx},
                                {i, j + 1, k, n + sx},    {i, j, k - 1, n - sxy},   {i, j, k + 1, n + sxy}};
      for (const auto& p : nb) {
        if (p[0] < 0 || p[1] < 0 || p[2] < 0 || p[0] >= r.size[0] || p[1] >= r.size[1] || p[2] >= r.size[2]) continue;
        if (island[size_t(p[3])] || !isLabel(p[3])) continue;
        island[size_t(p[3])] = id;
        queue.push_back(p[3]);
      }
    }
  }
  const int32_t keep = int32_t(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  int64_t changed = 0;
  for (int64_t n = 0; n < r.count(); ++n)
    if (island[size_t(n)] && island[size_t(n)] != keep) {
      const int64_t k = n / sxy, j = (n % sxy) / sx, i = n % sx;
      map.voxels[size_t(r.global(map, i, j, k))] = 0;
      ++changed;
    }
  return changed;
}

namespace {
int64_t brush(LabelMap& map, const core::Vec3& c, double radiusMm, uint8_t label, bool paint) {
  if (!(radiusMm > 0) || label == 0) return 0;
  const core::Grid& g = map.grid;
  double lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
  for (int corner = 0; corner < 8; ++corner) {
    const core::Vec3 p{c.x + ((corner & 1) ? radiusMm : -radiusMm), c.y + ((corner & 2) ? radiusMm : -radiusMm),
                       c.z + ((corner & 4) ? radiusMm : -radiusMm)};
    const core::Vec3 q = g.lpsToIndex(p);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], q[a]);
      hi[a] = std::max(hi[a], q[a]);
    }
  }
  int64_t b0[3], b1[3];
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(lo[a]) || !std::isfinite(hi[a])) return 0;
    b0[a] = std::max<int64_t>(0, int64_t(std::floor(lo[a])));
    b1[a] = std::min<int64_t>(g.dims[a] - 1, int64_t(std::ceil(hi[a])));
  }
  int64_t changed = 0;
  const double r2 = radiusMm * radiusMm;
  for (int64_t k = b0[2]; k <= b1[2]; ++k)
    for (int64_t j = b0[1]; j <= b1[1]; ++j)
      for (int64_t i = b0[0]; i <= b1[0]; ++i) {
        const core::Vec3 d = g.indexToLps(double(i), double(j), double(k)) - c;
        if (core::dot(d, d) > r2) continue;
        uint8_t& v = map.voxels[size_t(map.index(i, j, k))];
        if (paint && v == 0) {
          v = label;
          ++changed;
        } else if (!paint && v == label) {
          v = 0;
          ++changed;
        }
      }
  return changed;
}
}  // namespace

int64_t paintSphere(LabelMap& map, const core::Vec3& c, double radiusMm, uint8_t label) {
  return brush(map, c, radiusMm, label, true);
}
int64_t eraseSphere(LabelMap& map, const core::Vec3& c, double radiusMm, uint8_t label) {
  return brush(map, c, radiusMm, label, false);
}

}  // namespace segment
