// Volume samples and surface crossings in one front-to-back compositing (docs/picking.md,
// "Surfaces"). A crossing at s composites after every sample at s' < s and before the
// sample at or past it; its share of the pixel is opacity * T there. WYSIWYP finds the
// volume's intervals on the volume's own share of the pixel, A_v(s) (the surfaces'
// attenuation included, their steps not), so a crossing neither fragments nor inflates a
// volume interval; every crossing is a candidate of zero width whose jump is its share.
#include "picking/surface_pick.h"

#include <cmath>
#include <stdexcept>

#include "picking/baselines.h"
#include "picking/wysiwyp_intervals.h"

namespace picking {
namespace {

constexpr int kMaxSamplesPerRay = 1 << 22;  // as picker.cpp

struct Work {
  RaySamples samples;
  std::vector<double> sampleS, accVolume, accAll, share;  // per sample
  std::vector<double> crossShare, crossAccAll;            // per crossing
  OpacityCurve curve;
};
Work& work() {
  thread_local Work w;
  return w;
}

}  // namespace

PickResult pickWithSurfaces(const Scene& scene, const IndexFrame& frame, const SampleClassifier& classifier,
                            const Ray& ray, const PickOptions& o, const std::vector<SurfaceCrossing>& crossings) {
  PickResult r;
  r.maxValue = NAN;
  r.surfaceCrossings = static_cast<int>(crossings.size());
  const Vec3 origin = ray.originLps, unit = core::normalized(ray.direction);
  Work& w = work();
  const std::optional<RaySegment> seg = clipRay(scene, frame, ray);
  int n = 0;
  if (seg) {
    r.sEnter = seg->sEnter;
    r.sExit = seg->sExit;
    n = sampleCount(*seg, classifier.stepMm);
    if (n > kMaxSamplesPerRay) throw std::invalid_argument("the sample distance is too small for this volume");
    r.samples = n;
  }
  if (n > 0) {
    sampleRay(scene, frame, classifier, *seg, w.samples);
  } else {
    w.samples.value.clear();
    w.samples.opacity.clear();
  }
  w.sampleS.resize(n);
  for (int k = 0; k < n; ++k) w.sampleS[k] = sampleS(*seg, classifier.stepMm, k);
  const int kMax = maxValueSample(w.samples.value);
  if (kMax >= 0) {
    r.maxValue = w.samples.value[kMax];
    r.sMaxValue = w.sampleS[kMax];
  }

  // One front-to-back pass over samples and crossings (A += T a, T *= 1 - a, as composite()).
  const int nc = static_cast<int>(crossings.size());
  w.accVolume.resize(n);
  w.accAll.resize(n);
  w.share.resize(n);
  w.crossShare.resize(nc);
  w.crossAccAll.resize(nc);
  double a = 0, t = 1, av = 0;
  int c = 0;
  auto crossing = [&](int i) {
    const double share = t * crossings[i].opacity;
    a = std::min(1.0, a + share);
    t *= 1.0 - crossings[i].opacity;
    w.crossShare[i] = share;
    w.crossAccAll[i] = a;
  };
  for (int k = 0; k < n; ++k) {
    while (c < nc && crossings[c].s <= w.sampleS[k]) crossing(c++);
    const double alpha = w.samples.opacity[k];
    const double share = t * alpha;
    a = std::min(1.0, a + share);
    av = std::min(1.0, av + share);
    t *= 1.0 - alpha;
    w.accVolume[k] = av;
    w.accAll[k] = a;
    w.share[k] = share;
  }
  while (c < nc) crossing(c++);
  r.finalOpacity = a;

  // Compositing order: crossing i before sample k (-1: never fired).
  auto crossingFirst = [&](int i, int k) { return k < 0 || crossings[i].s <= w.sampleS[k]; };
  auto placeSample = [&](int k) {
    r.hit = true;
    r.kind = PickResult::Kind::Volume;
    r.s = std::min(std::max(w.sampleS[k], seg->sEnter), seg->sExit);
    r.positionLps = seg->at(r.s);
  };
  auto placeCrossing = [&](int i) {
    r.hit = true;
    r.kind = PickResult::Kind::Surface;
    r.surface = crossings[i].surface;
    r.triangle = crossings[i].triangle;
    r.s = crossings[i].s;
    r.positionLps = origin + r.s * unit;
  };
  // The earlier, in compositing order, of the first sample and the first crossing a rule
  // fires on (-1: never).
  auto placeFirst = [&](int k, int i, MissReason why) {
    if (k < 0 && i < 0) {
      r.hit = false;
      r.reason = why;
    } else if (i >= 0 && crossingFirst(i, k)) {
      placeCrossing(i);
    } else {
      placeSample(k);
    }
  };
  auto firstCrossing = [&](auto fires) {
    for (int i = 0; i < nc; ++i)
      if (fires(i)) return i;
    return -1;
  };

  switch (o.method) {
    case Method::FirstHit:
      placeFirst(firstHitSample(w.samples.opacity), firstCrossing([&](int i) { return crossings[i].opacity > 0; }),
                 MissReason::NothingVisible);
      return r;
    case Method::Threshold:
      placeFirst(firstSampleAbove(w.accAll, o.thresholdOpacity),
                 firstCrossing([&](int i) { return w.crossAccAll[i] > o.thresholdOpacity; }),
                 MissReason::ThresholdNotReached);
      return r;
    case Method::Isovalue:
      // A surface's own opacity is not corrected for any step; samples compare corrected.
      placeFirst(firstSampleAbove(w.samples.opacity, correctOpacity(o.isovalueOpacity, classifier.stepOverUnit)),
                 firstCrossing([&](int i) { return crossings[i].opacity > o.isovalueOpacity; }),
                 MissReason::ThresholdNotReached);
      return r;
    case Method::MaxValue:  // data values only: a surface has none
      if (kMax < 0) {
        r.reason = MissReason::NothingVisible;
        return r;
      }
      placeSample(kMax);
      return r;
    case Method::MaxContribution: {
      // The largest share T a among samples and crossings, front-most (in compositing
      // order) of equals.
      int k = 0, i = 0, bestK = -1, bestI = -1;
      double most = 0;
      while (k < n || i < nc) {
        const bool isCrossing = i < nc && (k >= n || crossings[i].s <= w.sampleS[k]);
        const double share = isCrossing ? w.crossShare[i] : w.share[k];
        if (share > most) {
          most = share;
          bestK = isCrossing ? -1 : k;
          bestI = isCrossing ? i : -1;
        }
        if (isCrossing) ++i;
        else ++k;
      }
      if (bestI >= 0) placeCrossing(bestI);
      else if (bestK >= 0) placeSample(bestK);
      else r.reason = MissReason::NothingVisible;
      return r;
    }
    case Method::Wysiwyp: break;
  }

  // WYSIWYP: the volume's intervals on A_v, and each crossing as a zero-width interval.
  std::vector<Interval> all;
  if (n > 0) {
    buildCurve(w.accVolume, w.sampleS[0], classifier.stepMm * seg->stepScale, o.derivativeScaleSteps, w.curve);
    const IntervalSearch search = findIntervals(w.curve, o.zeroBandRelative);
    all = search.intervals;
    if (o.wantProfile) {
      Profile p;
      for (int j = 0; j < static_cast<int>(w.curve.A.size()); ++j) p.s.push_back(w.curve.sOf(j));
      p.A = w.curve.A;
      p.dA = w.curve.dA;
      p.ddA = w.curve.ddA;
      r.profile = std::move(p);
    }
  }
  std::vector<Interval> merged;
  merged.reserve(all.size() + nc);
  std::size_t v = 0;
  for (int i = 0; i < nc; ++i) {
    while (v < all.size() && all[v].s0 < crossings[i].s) merged.push_back(all[v++]);
    merged.push_back({crossings[i].s, crossings[i].s, w.crossShare[i], crossings[i].surface});
  }
  while (v < all.size()) merged.push_back(all[v++]);
  int best = -1, runnerUp = -1;
  for (int i = 0; i < static_cast<int>(merged.size()); ++i) {
    const double jump = merged[i].jump;
    if (best < 0 || jump > merged[best].jump * (1 + 1e-9)) {
      runnerUp = best;
      best = i;
    } else if (runnerUp < 0 || jump > merged[runnerUp].jump * (1 + 1e-9)) {
      runnerUp = i;
    }
  }
  if (r.profile) {
    r.profile->intervals = merged;
    r.profile->chosen = best;
  }
  if (o.wantIntervals) r.intervals = merged;
  if (best < 0 || r.finalOpacity < o.nothingVisibleFloor || merged[best].jump < o.nothingVisibleFloor) {
    r.reason = MissReason::NothingVisible;
    return r;
  }
  const Interval& b = merged[best];
  r.jump = b.jump;
  r.runnerUpJump = runnerUp >= 0 ? merged[runnerUp].jump : 0.0;
  r.confidence = 1.0 - r.runnerUpJump / r.jump;
  if (b.surface >= 0) {
    // Which crossing: the one at this s of this surface.
    int i = 0;
    while (i < nc && !(crossings[i].s == b.s0 && crossings[i].surface == b.surface)) ++i;
    placeCrossing(i);
    r.sFront = r.sCentre = r.sBack = r.s;
    r.frontLps = r.centreLps = r.backLps = r.positionLps;
    return r;
  }
  auto clampS = [&](double s) { return std::min(std::max(s, seg->sEnter), seg->sExit); };
  r.sFront = clampS(b.s0);
  r.sBack = clampS(b.s1);
  r.sCentre = 0.5 * (r.sFront + r.sBack);
  r.frontLps = seg->at(r.sFront);
  r.centreLps = seg->at(r.sCentre);
  r.backLps = seg->at(r.sBack);
  r.hit = true;
  r.kind = PickResult::Kind::Volume;
  r.s = o.position == Position::Front ? r.sFront : r.sCentre;
  r.positionLps = seg->at(r.s);
  return r;
}

}  // namespace picking
