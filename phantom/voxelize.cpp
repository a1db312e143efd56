#include "phantom/voxelize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace phantom {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

bool overlaps(const Box& a, const Box& b) {
  for (int i = 0; i < 3; ++i)
    if (a.maxLps[i] < b.minLps[i] || b.maxLps[i] < a.minLps[i]) return false;
  return true;
}

// The LPS bounding box of slice k, including half a voxel around every sample.
Box sliceBounds(const core::Grid& g, int k) {
  Box box{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
  for (int c = 0; c < 8; ++c) {
    const Vec3 p = g.indexToLps((c & 1) ? g.dims[0] - 0.5 : -0.5, (c & 2) ? g.dims[1] - 0.5 : -0.5,
                              (c & 4) ? k + 0.5 : k - 0.5);
    for (int i = 0; i < 3; ++i) {
      box.minLps[i] = std::min(box.minLps[i], p[i]);
      box.maxLps[i] = std::max(box.maxLps[i], p[i]);
    }
  }
  return box;
}

// Fills samples m = 0..count-1 of the line lineOrigin + m * lineStep with the phantom's
// value. Each shape paints its analytic span; samples within one step of a span's ends are
// decided by contains() at pointAt(m), so the result equals valueAt(pointAt(m)) exactly.
template <class PointAt>
void paintLine(const std::vector<const Shape*>& shapes, double background, Vec3 lineOrigin,
               Vec3 lineStep, int count, const PointAt& pointAt, double* out) {
  std::fill(out, out + count, background);
  for (const Shape* shape : shapes) {
    for (Span span : intersectLine(shape->solid, lineOrigin, lineStep)) {
      const double lo = std::ceil(span.entryMm), hi = std::floor(span.exitMm);
      const double first = std::max(lo - 1, 0.0), last = std::min(hi + 1, count - 1.0);
      if (first > last) continue;
      for (int m = static_cast<int>(first); m <= static_cast<int>(last); ++m) {
        if ((m > lo && m < hi) || contains(shape->solid, pointAt(m))) out[m] = shape->value;
      }
    }
  }
}

void voxelizeSlice(const Phantom& phantom, const core::Grid& grid, const VoxelizeOptions& options,
                   int k, Voxels& out) {
  std::vector<const Shape*> shapes;
  const Box slice = sliceBounds(grid, k);
  for (const Shape& s : phantom.shapes)
    if (overlaps(bounds(s.solid), slice)) shapes.push_back(&s);

  const int nx = grid.dims[0], n = options.supersample;
  std::vector<double> row(nx), fine(static_cast<size_t>(nx) * n);
  const Vec3 fineStep = mul(grid.direction, {grid.spacingMm.x / n, 0, 0});
  for (int j = 0; j < grid.dims[1]; ++j) {
    if (n == 1) {
      const Vec3 origin = grid.indexToLps(0, j, k);
      paintLine(shapes, phantom.backgroundValue, origin, grid.indexToLps(1, j, k) - origin, nx,
                [&](int m) { return grid.indexToLps(m, j, k); }, row.data());
    } else {
      std::fill(row.begin(), row.end(), 0.0);
      const double offset0 = 0.5 / n - 0.5;
      for (int b = 0; b < n; ++b) {
        for (int c = 0; c < n; ++c) {
          const Vec3 origin = grid.indexToLps(offset0, j + offset0 + double(b) / n,
                                            k + offset0 + double(c) / n);
          paintLine(shapes, phantom.backgroundValue, origin, fineStep, nx * n,
                    [&](int m) { return origin + double(m) * fineStep; }, fine.data());
          for (int i = 0; i < nx; ++i)
            for (int a = 0; a < n; ++a) row[i] += fine[static_cast<size_t>(i) * n + a];
        }
      }
      const double inv = 1.0 / (n * n * n);
      for (double& v : row) v *= inv;
    }

    const int64_t base = int64_t{nx} * (j + int64_t{grid.dims[1]} * k);
    for (int i = 0; i < nx; ++i) {
      double v = row[i];
      if (options.noiseSigma > 0)
        v += options.noiseSigma * gaussianNoise(options.seed, static_cast<uint64_t>(base + i));
      if (out.type == core::VoxelType::Int16)
        out.int16Voxels[base + i] =
            static_cast<int16_t>(std::clamp(std::round(v), -32768.0, 32767.0));
      else
        out.floatVoxels[base + i] = static_cast<float>(v);
    }
  }
}

}  // namespace

double gaussianNoise(uint64_t seed, uint64_t index) {
  const uint64_t key = splitmix64(seed) ^ (index * 0xD1B54A32D192ED03ull);
  const double u1 = (static_cast<double>(splitmix64(key) >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(splitmix64(key + 1) >> 11) * 0x1.0p-53;       // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

Voxels voxelize(const Phantom& phantom, const core::Grid& grid, const VoxelizeOptions& options) {
  for (int i = 0; i < 3; ++i) {
    if (grid.dims[i] < 1) throw std::invalid_argument("grid dimensions must be positive");
    if (!(grid.spacingMm[i] > 0)) throw std::invalid_argument("grid spacing must be positive");
  }
  if (options.supersample < 1) throw std::invalid_argument("supersample must be >= 1");

  Voxels out;
  out.grid = grid;
  out.type = options.type;
  if (options.type == core::VoxelType::Int16)
    out.int16Voxels.resize(grid.voxelCount());
  else
    out.floatVoxels.resize(grid.voxelCount());

  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int threads = std::clamp(options.threads > 0 ? options.threads : int(hardware), 1,
                                 static_cast<int>(grid.dims[2]));
  // Slices are dealt round-robin so threads get similar work; each writes its own slices.
  auto work = [&](int first) {
    for (int k = first; k < grid.dims[2]; k += threads) voxelizeSlice(phantom, grid, options, k, out);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace phantom
