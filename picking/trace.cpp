#include "picking/trace.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace picking {

const char* traceStatusText(TraceStatus status) {
  switch (status) {
    case TraceStatus::NotStarted: return "nothing visible along the stroke";
    case TraceStatus::Tracing: return "tracing";
    case TraceStatus::Bridging: return "bridging a gap";
    case TraceStatus::Ended: return "trace ended: the structure was lost";
  }
  return "";
}

std::vector<Interval> visibleIntervals(const Picker& picker, const Ray& ray, const PickOptions& options) {
  PickOptions o = options;
  o.method = Method::Wysiwyp;
  o.wantIntervals = true;
  o.wantProfile = false;
  const PickResult r = picker.pick(ray, o);
  std::vector<Interval> out;
  if (!r.hit) return out;  // misses, or the final opacity / best jump is below the floor
  for (const Interval& i : r.intervals)
    if (i.jump >= options.nothingVisibleFloor) out.push_back(i);
  return out;
}

Tracer::Tracer(const Picker& picker, TraceOptions options)
    : picker_(picker), options_(options), frame_(indexFrame(picker.scene().volume)) {}

namespace {

double distanceToLine(Vec3 p, const Ray& ray, Vec3 unit) {
  const Vec3 d = p - ray.originLps;
  return norm(d - dot(d, unit) * unit);
}

}  // namespace

TraceStep Tracer::add(const Ray& ray) {
  TraceStep step;
  points_.emplace_back();
  if (status_ == TraceStatus::Ended) {
    step.status = status_;
    return step;
  }
  const Vec3 unit = normalized(ray.direction);
  const std::vector<Interval> candidates = visibleIntervals(picker_, ray, options_.pick);
  step.candidates = static_cast<int>(candidates.size());
  int largest = -1;
  for (int i = 0; i < step.candidates; ++i)
    if (largest < 0 || candidates[i].jump > candidates[largest].jump * (1 + 1e-9)) largest = i;
  auto centreOf = [&](const Interval& i) { return ray.originLps + (0.5 * (i.s0 + i.s1)) * unit; };

  int chosen = -1;
  if (accepted_.empty()) {
    chosen = largest;  // the stroke starts on what plain WYSIWYP shows
  } else {
    const Vec3 last = accepted_.back();
    const double sideways = distanceToLine(last, ray, unit);
    const double bound = options_.continuityMm + options_.depthSlope * sideways;
    // Measured to the interval's nearest point, not its centre: a vessel running in depth
    // gives a long interval whose centre moves fast while the vessel itself stays close.
    const double sLast = dot(last - ray.originLps, unit);
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < step.candidates; ++i) {
      const double s = std::min(std::max(sLast, candidates[i].s0), candidates[i].s1);
      const double d = norm(ray.originLps + s * unit - last);
      if (d <= bound && d < best) {
        best = d;
        chosen = i;
      }
    }
    if (chosen < 0) {
      status_ = sideways > options_.maxGapMm ? TraceStatus::Ended : TraceStatus::Bridging;
      step.status = status_;
      return step;
    }
  }
  if (chosen < 0) {
    step.status = status_;  // still NotStarted
    return step;
  }
  const Vec3 p = centreOf(candidates[chosen]);
  accepted_.push_back(p);
  points_.back() = p;
  status_ = TraceStatus::Tracing;
  step.point = p;
  step.status = status_;
  step.largestJump = chosen == largest;
  return step;
}

Polyline Tracer::curve() const {
  Polyline line = smooth(thin(accepted_, options_.thinningMm), options_.smoothingMm);
  if (line.size() < 2 || arcLength(line) <= 0) return {};
  if (options_.recentre) {
    const std::vector<double> s = arcLengths(line);
    Polyline moved(line.size());
    for (size_t i = 0; i < line.size(); ++i)
      moved[i] = recentre(picker_.scene(), frame_, line[i], tangentAtArcLength(line, s, s[i]), options_.recentring);
    line = smooth(moved, options_.smoothingMm);
  }
  return line;
}

TraceResult trace(const Picker& picker, const std::vector<Ray>& rays, const TraceOptions& options) {
  Tracer tracer(picker, options);
  for (const Ray& r : rays) tracer.add(r);
  TraceResult out;
  out.points = tracer.points();
  out.curve = tracer.curve();
  out.status = tracer.status();
  return out;
}

}  // namespace picking
