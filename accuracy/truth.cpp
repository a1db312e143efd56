#include "accuracy/truth.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace accuracy {
namespace {

using core::Vec3;

// A grid whose index of a world point exists (a non-singular direction).
bool invertible(const core::Grid& g) {
  core::Mat3 unused;
  return core::inverse(g.direction, unused);
}

double voxel(const picking::VolumeView& v, int i, int j, int k) {
  const int64_t n = i + v.grid.dims[0] * (j + v.grid.dims[1] * k);
  return v.type == core::VoxelType::Int16 ? static_cast<const int16_t*>(v.voxels)[n]
                                             : static_cast<const float*>(v.voxels)[n];
}

// Trilinear interpolation at a continuous index inside the box of voxel centres.
double trilinear(const picking::VolumeView& v, Vec3 idx) {
  int base[3];
  double frac[3];
  for (int a = 0; a < 3; ++a) {
    const int n = static_cast<int>(v.grid.dims[a]);
    const double c = std::clamp(idx[a], 0.0, double(n - 1));
    base[a] = std::min(static_cast<int>(std::floor(c)), std::max(0, n - 2));
    frac[a] = n > 1 ? c - base[a] : 0.0;
  }
  double sum = 0;
  for (int corner = 0; corner < 8; ++corner) {
    double w = 1;
    int at[3];
    for (int a = 0; a < 3; ++a) {
      const int up = (corner >> a) & 1;
      w *= up ? frac[a] : 1 - frac[a];
      at[a] = std::min(base[a] + up, static_cast<int>(v.grid.dims[a]) - 1);
    }
    if (w > 0) sum += w * voxel(v, at[0], at[1], at[2]);
  }
  return sum;
}

double clampedOpacity(const picking::TransferFunction& tf, double value) {
  return std::clamp(tf.scalarOpacity(value), 0.0, 1.0);
}

}  // namespace

std::optional<SpanMm> volumeSpan(const picking::VolumeView& volume, const picking::Ray& ray) {
  const core::Grid& g = volume.grid;
  if (!invertible(g)) return std::nullopt;
  const Vec3 o = g.lpsToIndex(ray.originLps);
  const Vec3 d = g.lpsToIndex(ray.originLps + ray.direction) - o;  // index units per mm
  double enter = 0, exit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double hi = volume.grid.dims[a] - 1.0;
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < 0 || o[a] > hi) return std::nullopt;
      continue;
    }
    double t0 = (0 - o[a]) / d[a], t1 = (hi - o[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    exit = std::min(exit, t1);
  }
  if (!(exit > enter)) return std::nullopt;
  return SpanMm{enter, exit};
}

std::vector<LabelledSegment> phantomSegments(const phantom::Phantom& phantom, const picking::Ray& ray,
                                             SpanMm span) {
  std::vector<double> cuts{span.enterMm, span.exitMm};
  for (const phantom::ShapeSpans& s : phantom.spans(ray))
    for (const phantom::Span& piece : s.spans)
      for (double t : {piece.entryMm, piece.exitMm})
        if (t > span.enterMm && t < span.exitMm) cuts.push_back(t);
  std::sort(cuts.begin(), cuts.end());
  std::vector<LabelledSegment> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (!(cuts[i + 1] > cuts[i])) continue;
    const Vec3 mid = ray.originLps + (0.5 * (cuts[i] + cuts[i + 1])) * ray.direction;
    LabelledSegment seg{cuts[i], cuts[i + 1], phantom.backgroundValue, "background"};
    for (auto it = phantom.shapes.rbegin(); it != phantom.shapes.rend(); ++it) {
      if (!phantom::contains(it->solid, mid)) continue;
      seg.value = it->value;
      seg.structure = it->name;
      break;
    }
    out.push_back(seg);
  }
  return out;
}

std::vector<LabelledSegment> sampledFieldSegments(const picking::VolumeView& volume, const picking::Ray& ray,
                                                  SpanMm span, double stepMm,
                                                  const picking::TransferFunction& tf) {
  std::vector<LabelledSegment> out;
  if (!invertible(volume.grid) || !(stepMm > 0)) return out;
  const int n = static_cast<int>(std::ceil((span.exitMm - span.enterMm) / stepMm));
  int runs = 0;
  bool inRun = false;
  for (int i = 0; i < n; ++i) {
    const double s0 = span.enterMm + i * stepMm, s1 = std::min(span.exitMm, s0 + stepMm);
    const double value = trilinear(volume, volume.grid.lpsToIndex(ray.originLps + (0.5 * (s0 + s1)) * ray.direction));
    const bool visible = clampedOpacity(tf, value) > 0;
    if (visible && !inRun) ++runs;
    inRun = visible;
    out.push_back({s0, s1, value, visible ? "run " + std::to_string(runs) : std::string()});
  }
  return out;
}

std::optional<Truth> dominantStructure(const std::vector<LabelledSegment>& segments,
                                       const picking::TransferFunction& tf) {
  std::vector<Truth> structures;
  double transmittance = 1;
  std::string previous;
  for (const LabelledSegment& seg : segments) {
    const double a = clampedOpacity(tf, seg.value);
    const double lengthUnits = (seg.endMm - seg.startMm) / tf.opacityUnitDistanceMm;
    const double segmentOpacity = a >= 1 ? 1.0 : -std::expm1(lengthUnits * std::log1p(-a));
    const double contribution = transmittance * segmentOpacity;
    transmittance -= contribution;
    if (seg.structure.empty()) {
      previous.clear();
      continue;
    }
    if (structures.empty() || seg.structure != previous)
      structures.push_back({seg.structure, seg.startMm, seg.endMm, 0, 0});
    structures.back().sBackMm = seg.endMm;
    structures.back().contribution += contribution;
    previous = seg.structure;
  }
  int best = -1;
  for (int i = 0; i < static_cast<int>(structures.size()); ++i)
    if (best < 0 || structures[i].contribution > structures[best].contribution) best = i;
  if (best < 0 || !(structures[best].contribution > 0)) return std::nullopt;
  Truth truth = structures[best];
  for (int i = 0; i < static_cast<int>(structures.size()); ++i)
    if (i != best) truth.runnerUpContribution = std::max(truth.runnerUpContribution, structures[i].contribution);
  return truth;
}

double toleranceMm(const Truth& truth, const picking::VolumeView& volume) {
  const double voxelMm = std::max({volume.grid.spacingMm.x, volume.grid.spacingMm.y, volume.grid.spacingMm.z});
  return std::max(voxelMm, 0.25 * truth.thicknessMm());
}

}  // namespace accuracy
