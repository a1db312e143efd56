#include "picking/sampling.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <array>
#include <algorithm>

#include "picking/voxel_sampler.h"

namespace picking {

int sampleCount(const RaySegment& segment, double sampleDistanceMm) {
  const double stepMm = sampleDistanceMm * segment.stepScale;
  if (!(stepMm > 0)) return 0;
  const double s0 = firstSampleS(segment, sampleDistanceMm);
  double sLast = segment.sExit;
  if (segment.exitOnClipPlane) {  // one sample at or past the plane, inside the box
    const double k = std::ceil((segment.sExit - s0) / stepMm - 1e-9);
    sLast = std::min(segment.sBoxExit, s0 + std::max(k, 0.0) * stepMm);
  }
  const double steps = (sLast - s0) / stepMm;
  if (!(steps > -1e-9)) return 0;
  if (steps >= std::numeric_limits<int>::max() - 1.0) return std::numeric_limits<int>::max();  // caller refuses
  // The tolerance keeps a sample that lands on the exit point despite rounding.
  return static_cast<int>(std::floor(steps + 1e-9)) + 1;
}

SampleClassifier::SampleClassifier(const Scene& scene) {
  stepMm = scene.sampleDistanceMm;
  const double unit = scene.tf.opacityUnitDistanceMm > 0 ? scene.tf.opacityUnitDistanceMm : 1.0;
  stepOverUnit = stepMm / unit;
  maximumIntensity = scene.blend == BlendMode::MaximumIntensity;
  // In voxel units, as the renderer's table over the texture (picking/transfer_function.h).
  correctedOpacity = OpacityTable(scalarInVoxelUnits(scene.tf.scalarOpacity, scene.volume.rescale), stepOverUnit,
                                  scene.volume.type);
  gradientOpacity = gradientInVoxelUnits(scene.tf.gradientOpacity, scene.volume.rescale);
  useGradientOpacity = scene.gradientOpacity && !scene.tf.gradientOpacity.points.empty();
  if (scene.renderer != Renderer::Cpu) return;
  // vtkFixedPointVolumeRayCastMapper::UpdateColorTable: integer data whose range spans at
  // most 32767 gets one entry per value (scale 1); other data 32768 entries over its range.
  // Entries are the TF at min + i * range / (size - 1), corrected for the step (composite
  // only, where a > 0.0001) in float, then stored as round(a * 32767).
  fixedPoint = true;
  const std::array<double, 2> range = scene.voxelRange.value_or(std::array<double, 2>{0.0, 0.0});
  const double span = range[1] - range[0];
  int size = 1;
  tableShift = static_cast<float>(-range[0]);
  tableScale = 1.0f;
  if (scene.volume.type == VoxelType::Float32 || span > 32767) {
    size = 32768;
    if (span > 0) tableScale = static_cast<float>(32767.0 / span);
  } else {
    size = static_cast<int>(span + 1);
  }
  const PiecewiseLinear opacity = scalarInVoxelUnits(scene.tf.scalarOpacity, scene.volume.rescale);
  const double factor = static_cast<float>(stepMm) / unit;  // VTK's SampleDistance is a float
  opacity15.resize(size);
  for (int i = 0; i < size; ++i) {
    const double x = size > 1 ? range[0] + i * span / (size - 1) : range[0];
    float a = static_cast<float>(opacity(x));
    if (!maximumIntensity && a > 0.0001f) a = static_cast<float>(1.0 - std::pow(1.0 - double(a), factor));
    opacity15[i] = static_cast<unsigned short>(a * 32767.0 + 0.5);
  }
}

namespace {

// Positions in continuous voxel indices: p_k = base + k * step (no accumulated drift).
struct IndexLine {
  Vec3 base, step;
};

IndexLine indexLine(const IndexFrame& frame, const RaySegment& seg, double stepMm) {
  return {worldToIndex(frame, seg.at(sampleS(seg, stepMm, 0))),
          mul(frame.worldToIndex, (stepMm * seg.stepScale) * seg.unitDirection)};
}

template <class T>
double fetch(const VoxelSampler<T>& grid, bool linear, double x, double y, double z) {
  return linear ? grid.linear(x, y, z) : grid.nearest(x, y, z);
}

// |grad f| as VTK 9.1's shader hands it to the gradient-opacity function: central differences
// one voxel either side, scaled per axis by avgSpacing / spacing, i.e. value per average
// spacing (= value per mm for 1 mm voxels); measured in tests/consistency.
template <class T>
double gradientMagnitude(const VoxelSampler<T>& grid, const Vec3& spacingMm, bool linear, Vec3 p) {
  const double avgSpacingMm = (spacingMm.x + spacingMm.y + spacingMm.z) / 3.0;
  double sum = 0;
  for (int a = 0; a < 3; ++a) {
    if (grid.dims[a] < 2) continue;
    Vec3 lo = p, hi = p;
    lo[a] -= 1;
    hi[a] += 1;
    const double d = (fetch(grid, linear, hi.x, hi.y, hi.z) - fetch(grid, linear, lo.x, lo.y, lo.z)) *
                     avgSpacingMm / (2 * spacingMm[a]);
    sum += d * d;
  }
  return std::sqrt(sum);
}

// The one voxel-reading loop, shared by the picker and the touch-only floor.
template <class T>
void readValues(const VoxelSampler<T>& grid, bool linear, const IndexLine& line, int n, double* value) {
  constexpr int kAhead = 8;  // samples between a prefetch and its use
  for (int k = 0; k < n; ++k) {
    const double x = line.base.x + k * line.step.x;
    const double y = line.base.y + k * line.step.y;
    const double z = line.base.z + k * line.step.z;
    if (linear && k + kAhead < n)
      grid.prefetch(x + kAhead * line.step.x, y + kAhead * line.step.y, z + kAhead * line.step.z);
    const double v = linear ? grid.linear(x, y, z) : grid.nearest(x, y, z);
    value[k] = std::isfinite(v) ? v : NAN;  // non-finite data is transparent (docs/picking.md)
  }
}

// vtkFixedPointVolumeRayCastMapper's sampling, re-derived from its 9.1 source: positions in
// voxels times 32767 (VTKKW_FP_SCALE) as unsigned integers whose low 15 bits are the
// fraction, stepped by an integer increment; the eight corners converted to table indices
// (unsigned)(scale * (voxel + shift)) and weighted by 15-bit products, the sum rounded up by
// 0x7fff >> 15 (so the weights add to ~32765/32768); nearest = the cell's low corner.
inline std::int64_t toFixed(double x) { return static_cast<std::int64_t>(x * 32767.0 + 0.5); }
inline std::int64_t toFixedDir(double d) {
  const std::int64_t m = static_cast<std::int64_t>(std::abs(d) * 32767.0 + 0.5);
  return d < 0 ? -m : m;
}

template <class T>
void readFixedPoint(const VoxelSampler<T>& grid, const SampleClassifier& c, bool linear, const IndexLine& line,
                    int n, unsigned* index) {
  const std::int64_t p0[3] = {toFixed(line.base.x), toFixed(line.base.y), toFixed(line.base.z)};
  const std::int64_t dp[3] = {toFixedDir(line.step.x), toFixedDir(line.step.y), toFixedDir(line.step.z)};
  const unsigned last = static_cast<unsigned>(c.opacity15.size() - 1);
  auto corner = [&](std::ptrdiff_t off) {
    const float v = static_cast<float>(c.tableScale * (static_cast<float>(grid.voxels[off]) + c.tableShift));
    return v > 0 ? static_cast<std::uint32_t>(v) : 0u;
  };
  for (int k = 0; k < n; ++k) {
    std::uint32_t cell[3], w2[3];
    std::ptrdiff_t off = 0, inc[3];
    for (int a = 0; a < 3; ++a) {
      std::int64_t p = p0[a] + k * dp[a];
      if (p < 0) p = 0;
      std::int64_t i = p >> 15;
      std::uint32_t f = static_cast<std::uint32_t>(p & 0x7fff);
      const std::int64_t hi = std::max(0, grid.dims[a] - 2);
      if (i > hi) {  // outside the clipped box only through rounding: clamp like the box
        i = grid.dims[a] - 1 > hi ? hi : 0;
        f = grid.dims[a] > 1 ? 0x7fff : 0;
      }
      cell[a] = static_cast<std::uint32_t>(i);
      w2[a] = grid.stride[a] ? f : 0;
      inc[a] = grid.stride[a];
      off += cell[a] * grid.stride[a];
    }
    if (!linear) {
      index[k] = std::min(corner(off), last);
      continue;
    }
    const std::uint32_t w1[3] = {(~w2[0]) & 0x7fff, (~w2[1]) & 0x7fff, (~w2[2]) & 0x7fff};
    const std::uint32_t w1Xw1Y = (0x4000 + w1[0] * w1[1]) >> 15, w2Xw1Y = (0x4000 + w2[0] * w1[1]) >> 15;
    const std::uint32_t w1Xw2Y = (0x4000 + w1[0] * w2[1]) >> 15, w2Xw2Y = (0x4000 + w2[0] * w2[1]) >> 15;
    auto w = [](std::uint32_t xy, std::uint32_t z) { return (0x4000 + xy * z) >> 15; };
    const std::uint32_t sum = corner(off) * w(w1Xw1Y, w1[2]) + corner(off + inc[0]) * w(w2Xw1Y, w1[2]) +
                              corner(off + inc[1]) * w(w1Xw2Y, w1[2]) +
                              corner(off + inc[0] + inc[1]) * w(w2Xw2Y, w1[2]) +
                              corner(off + inc[2]) * w(w1Xw1Y, w2[2]) +
                              corner(off + inc[0] + inc[2]) * w(w2Xw1Y, w2[2]) +
                              corner(off + inc[1] + inc[2]) * w(w1Xw2Y, w2[2]) +
                              corner(off + inc[0] + inc[1] + inc[2]) * w(w2Xw2Y, w2[2]);
    index[k] = std::min((0x7fffu + sum) >> 15, last);
  }
}

template <class T>
void classifyFixedPoint(const Scene& scene, const SampleClassifier& c, const IndexLine& line, int n, RaySamples& out) {
  const VoxelSampler<T> grid(scene.volume);
  thread_local std::vector<unsigned> index;
  index.resize(n);
  readFixedPoint(grid, c, scene.interpolation == Interpolation::Linear, line, n, index.data());
  out.value.resize(n);
  out.opacity15.resize(n);
  const double invScale = 1.0 / c.tableScale;
  for (int k = 0; k < n; ++k) {
    out.value[k] = index[k] * invScale - c.tableShift;  // back to voxel units
    out.opacity15[k] = c.opacity15[index[k]];
  }
  if (c.maximumIntensity) {
    out.opacity.clear();
    return;
  }
  out.opacity.resize(n);
  for (int k = 0; k < n; ++k) out.opacity[k] = out.opacity15[k] / 32767.0;
}

// Samples are classified in voxel units; what the picker reports is in data values.
void toValues(const Rescale& r, std::vector<double>& value) { r.toValues(value.begin(), value.end()); }

template <class T>
void classifyTyped(const Scene& scene, const SampleClassifier& c, const IndexLine& line, int n, RaySamples& out) {
  const VoxelSampler<T> grid(scene.volume);
  const bool linear = scene.interpolation == Interpolation::Linear;
  out.value.resize(n);
  double* value = out.value.data();
  readValues(grid, linear, line, n, value);
  if (c.maximumIntensity) {
    out.opacity.clear();
    return;
  }
  out.opacity.resize(n);
  double* opacity = out.opacity.data();
  if (!c.useGradientOpacity) {
    for (int k = 0; k < n; ++k) opacity[k] = std::isnan(value[k]) ? 0.0 : c.correctedOpacity(value[k]);
    return;
  }
  for (int k = 0; k < n; ++k) {
    if (std::isnan(value[k])) {
      opacity[k] = 0;
      continue;
    }
    const Vec3 p = line.base + double(k) * line.step;
    const double g = gradientMagnitude(grid, scene.volume.grid.spacingMm, linear, p);
    // VTK multiplies its corrected scalar opacity by the (uncorrected) gradient opacity.
    opacity[k] = c.correctedOpacity(value[k]) * (std::isfinite(g) ? c.gradientOpacity(g) : 0.0);
  }
}

template <class T>
void sampleTyped(const Scene& scene, const SampleClassifier& c, const IndexLine& line, int n, RaySamples& out) {
  if (c.fixedPoint)
    classifyFixedPoint<T>(scene, c, line, n, out);
  else
    classifyTyped<T>(scene, c, line, n, out);
  toValues(scene.volume.rescale, out.value);
}

template <class T>
double touchTyped(const Scene& scene, const IndexLine& line, int n) {
  thread_local std::vector<double> value;
  value.resize(n);
  readValues(VoxelSampler<T>(scene.volume), scene.interpolation == Interpolation::Linear, line, n, value.data());
  double sum = 0;
  for (double v : value) sum += v;
  return sum;
}

}  // namespace

void sampleRay(const Scene& scene, const IndexFrame& frame, const SampleClassifier& classifier,
               const RaySegment& segment, RaySamples& out) {
  const int n = sampleCount(segment, classifier.stepMm);
  const IndexLine line = indexLine(frame, segment, classifier.stepMm);
  if (scene.volume.type == VoxelType::Int16)
    sampleTyped<int16_t>(scene, classifier, line, n, out);
  else
    sampleTyped<float>(scene, classifier, line, n, out);
  if (scene.scissors.empty()) return;
  // Scissors skip a sample as the renderer does (no contribution, the grid goes on): it is
  // not finite to every method, and transparent.
  const double s0 = firstSampleS(segment, classifier.stepMm), ds = classifier.stepMm * segment.stepScale;
  for (int k = 0; k < n; ++k) {
    if (!cutAway(scene.scissors, segment.at(s0 + k * ds))) continue;
    out.value[k] = std::numeric_limits<double>::quiet_NaN();
    if (!out.opacity.empty()) out.opacity[k] = 0;
  }
}

double touchRay(const Scene& scene, const IndexFrame& frame, const RaySegment& segment) {
  const int n = sampleCount(segment, scene.sampleDistanceMm);
  const IndexLine line = indexLine(frame, segment, scene.sampleDistanceMm);
  return scene.volume.type == VoxelType::Int16 ? touchTyped<int16_t>(scene, line, n)
                                               : touchTyped<float>(scene, line, n);
}

}  // namespace picking
