// Picker: clip, sample, composite once per ray, then apply the requested method.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>
#include <stdexcept>

#include "picking/baselines.h"
#include "picking/compositing.h"
#include "picking/pick.h"
#include "picking/ray_clip.h"
#include "picking/sampling.h"
#include "picking/surface_pick.h"
#include "picking/wysiwyp_intervals.h"

namespace picking {

struct Picker::Prepared {
  IndexFrame frame;
  SampleClassifier classifier;
  std::vector<std::shared_ptr<const SurfaceBvh>> surfaces;  // one per Scene::surfaces entry
};

namespace {

// More samples than this on one ray means a sample distance far below anything rendered.
constexpr int kMaxSamplesPerRay = 1 << 22;

// Per-thread scratch so that a pick allocates nothing once warmed up.
struct Scratch {
  RaySamples samples;
  std::vector<double> accumulated, contribution;
  OpacityCurve curve;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

void place(PickResult& r, const RaySegment& seg, double s) {
  r.hit = true;
  r.s = std::min(std::max(s, seg.sEnter), seg.sExit);
  r.positionLps = seg.at(r.s);
}

void miss(PickResult& r, MissReason why) {
  r.hit = false;
  r.reason = why;
}

void pickWysiwyp(PickResult& r, const RaySegment& seg, const PickOptions& o, double stepMm, Scratch& w) {
  buildCurve(w.accumulated, sampleS(seg, stepMm, 0), stepMm * seg.stepScale, o.derivativeScaleSteps, w.curve);
  const IntervalSearch search = findIntervals(w.curve, o.zeroBandRelative);
  if (o.wantProfile) {
    Profile p;
    for (int j = 0; j < static_cast<int>(w.curve.A.size()); ++j) p.s.push_back(w.curve.sOf(j));
    p.A = w.curve.A;
    p.dA = w.curve.dA;
    p.ddA = w.curve.ddA;
    p.intervals = search.intervals;
    p.chosen = search.best;
    r.profile = std::move(p);
  }
  if (o.wantIntervals) r.intervals = search.intervals;
  if (search.best < 0 || r.finalOpacity < o.nothingVisibleFloor ||
      search.intervals[search.best].jump < o.nothingVisibleFloor)
    return miss(r, MissReason::NothingVisible);
  const Interval& best = search.intervals[search.best];
  auto clampS = [&](double s) { return std::min(std::max(s, seg.sEnter), seg.sExit); };
  r.sFront = clampS(best.s0);
  r.sBack = clampS(best.s1);
  r.sCentre = 0.5 * (r.sFront + r.sBack);
  r.frontLps = seg.at(r.sFront);
  r.centreLps = seg.at(r.sCentre);
  r.backLps = seg.at(r.sBack);
  r.jump = best.jump;
  r.runnerUpJump = search.runnerUp >= 0 ? search.intervals[search.runnerUp].jump : 0.0;
  r.confidence = 1.0 - r.runnerUpJump / r.jump;
  place(r, seg, o.position == Position::Front ? r.sFront : r.sCentre);
}

// Maximum-intensity blend: the pixel shows the maximum-value sample alone, with the TF's
// (uncorrected, as VTK) opacity of that value. Every method applies its rule to that one
// sample; WYSIWYP's interval collapses onto it.
void pickMaximumIntensity(PickResult& r, const Scene& scene, const RaySegment& seg, const PickOptions& o) {
  const RaySamples& samples = scratch().samples;
  const int k = maxValueSample(samples.value);
  if (k < 0) return miss(r, MissReason::NothingVisible);
  // The CPU ray caster looks the maximum up in its 15-bit table (uncorrected for MIP).
  const double alpha = scene.renderer == Renderer::Cpu ? samples.opacity15[k] / 32767.0
                                                       : scene.tf.scalarOpacity(r.maxValue);
  r.finalOpacity = alpha;
  bool fires = alpha >= o.nothingVisibleFloor;
  MissReason why = MissReason::NothingVisible;
  switch (o.method) {
    case Method::MaxValue: fires = true; break;
    case Method::FirstHit: fires = alpha > 0; break;
    case Method::Threshold: fires = alpha > o.thresholdOpacity; why = MissReason::ThresholdNotReached; break;
    case Method::Isovalue: fires = alpha > o.isovalueOpacity; why = MissReason::ThresholdNotReached; break;
    case Method::Wysiwyp:
    case Method::MaxContribution: break;
  }
  if (!fires) return miss(r, why);
  place(r, seg, r.sMaxValue);
  if (o.method == Method::Wysiwyp) {
    if (o.wantIntervals) r.intervals = {{r.s, r.s, alpha}};
    r.sFront = r.sCentre = r.sBack = r.s;
    r.frontLps = r.centreLps = r.backLps = r.positionLps;
    r.jump = alpha;
    r.confidence = 1.0;
  }
}

template <class T>
std::array<double, 2> rangeOf(const T* v, std::size_t n) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = v[i];
    if (x < lo) lo = x;
    if (x > hi) hi = x;
  }
  if (!(lo <= hi)) lo = hi = 0;
  return {lo, hi};
}

}  // namespace

std::vector<std::string> refusedEffects(const Scene& scene) {
  std::vector<std::string> out;
  if (scene.renderer == Renderer::Cpu && scene.gradientOpacity && !scene.tf.gradientOpacity.points.empty())
    out.push_back(
        "gradient opacity is not available with the CPU ray caster (vtkFixedPointVolumeRayCastMapper "
        "quantises gradient magnitudes to 8 bits per voxel, which the picker does not simulate); "
        "use the GPU renderer for it");
  return out;
}

Picker::Picker(const Scene& scene) : scene_(scene) {
  const std::vector<std::string> refused = refusedEffects(scene);
  if (!refused.empty()) throw std::invalid_argument(refused.front());
  const VolumeView& v = scene.volume;
  if (v.voxels == nullptr || v.grid.dims[0] < 1 || v.grid.dims[1] < 1 || v.grid.dims[2] < 1)
    throw std::invalid_argument("the scene has no voxels");
  if (!(scene.sampleDistanceMm > 0) || !std::isfinite(scene.sampleDistanceMm))
    throw std::invalid_argument("the sample distance must be a positive number of mm");
  for (int a = 0; a < 3; ++a)
    if (!(v.grid.spacingMm[a] > 0) || !std::isfinite(v.grid.spacingMm[a]))
      throw std::invalid_argument("the voxel spacing must be positive");
  if (scene_.renderer == Renderer::Cpu && !scene_.voxelRange) {
    const std::size_t n = std::size_t(v.grid.dims[0]) * v.grid.dims[1] * v.grid.dims[2];
    scene_.voxelRange = v.type == VoxelType::Int16 ? rangeOf(static_cast<const int16_t*>(v.voxels), n)
                                                   : rangeOf(static_cast<const float*>(v.voxels), n);
  }
  auto prepared = std::make_shared<Prepared>();
  prepared->frame = indexFrame(v);
  prepared->surfaces = prepareSurfaces(scene.surfaces);  // surface.h: a BVH per mesh
  if (!prepared->frame.valid) throw std::invalid_argument("the volume's direction matrix is singular");
  prepared->classifier = SampleClassifier(scene_);
  prepared_ = std::move(prepared);
}

PickResult Picker::pick(const Ray& ray, const PickOptions& options) const {
  if (!prepared_->surfaces.empty() && !prepared_->classifier.maximumIntensity) {  // surface_pick.h
    thread_local std::vector<SurfaceCrossing> crossings;
    crossSurfaces(scene_.surfaces, prepared_->surfaces, ray.originLps, core::normalized(ray.direction), crossings);
    if (!crossings.empty())
      return pickWithSurfaces(scene_, prepared_->frame, prepared_->classifier, ray, options, crossings);
  }
  PickResult r;
  r.maxValue = NAN;
  const std::optional<RaySegment> seg = clipRay(scene_, prepared_->frame, ray);
  if (!seg) {
    miss(r, MissReason::MissesVolume);
    return r;
  }
  r.sEnter = seg->sEnter;
  r.sExit = seg->sExit;
  const SampleClassifier& classifier = prepared_->classifier;
  int n = sampleCount(*seg, classifier.stepMm);
  if (classifier.fixedPoint && n > 0) {
    // vtkFixedPointVolumeRayCastMapper::ComputeRayInfo re-derives the first sample from the
    // near plane along the dominant axis and casts nothing unless it lies at index > 0 on
    // every axis: rays entering next to an edge where an index falls towards 0 stay blank.
    const Vec3 first = worldToIndex(prepared_->frame, seg->at(sampleS(*seg, classifier.stepMm, 0)));
    if (!(first.x > 0 && first.y > 0 && first.z > 0)) n = 0;
  }
  if (n > kMaxSamplesPerRay) throw std::invalid_argument("the sample distance is too small for this volume");
  r.samples = n;
  if (n == 0) {  // the segment is shorter than the first sample's offset
    miss(r, MissReason::NothingVisible);
    return r;
  }
  Scratch& w = scratch();
  sampleRay(scene_, prepared_->frame, classifier, *seg, w.samples);
  const int kMax = maxValueSample(w.samples.value);
  if (kMax >= 0) {
    r.maxValue = w.samples.value[kMax];
    r.sMaxValue = sampleS(*seg, classifier.stepMm, kMax);
  }
  if (classifier.maximumIntensity) {
    pickMaximumIntensity(r, scene_, *seg, options);
    return r;
  }
  const bool wantContribution = options.method == Method::MaxContribution;
  r.finalOpacity = classifier.fixedPoint
                       ? compositeFixedPoint(w.samples.opacity15, w.accumulated, wantContribution ? &w.contribution : nullptr)
                       : composite(w.samples.opacity, w.accumulated, wantContribution ? &w.contribution : nullptr);
  auto placeSample = [&](int k, MissReason why) {
    if (k < 0) return miss(r, why);
    place(r, *seg, sampleS(*seg, classifier.stepMm, k));
  };
  switch (options.method) {
    case Method::Wysiwyp:
      pickWysiwyp(r, *seg, options, classifier.stepMm, w);
      break;
    case Method::FirstHit:
      placeSample(firstHitSample(w.samples.opacity), MissReason::NothingVisible);
      break;
    case Method::Threshold:
      placeSample(firstSampleAbove(w.accumulated, options.thresholdOpacity), MissReason::ThresholdNotReached);
      break;
    case Method::Isovalue:
      // Corrected opacities keep the order of uncorrected ones: compare with the corrected limit.
      placeSample(firstSampleAbove(w.samples.opacity, correctOpacity(options.isovalueOpacity, classifier.stepOverUnit)),
                  MissReason::ThresholdNotReached);
      break;
    case Method::MaxValue:
      placeSample(kMax, MissReason::NothingVisible);
      break;
    case Method::MaxContribution:
      placeSample(maxContributionSample(w.contribution), MissReason::NothingVisible);
      break;
  }
  return r;
}

}  // namespace picking
