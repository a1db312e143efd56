// Tracing what is seen (docs/trace.md): a stroke of rays, one per mouse move, follows the
// visible structure it started on. Each ray's candidates are WYSIWYP's intervals whose jump
// reaches the nothing-visible floor; the trace takes the one nearest its previous point
// (within a bound), not the largest jump, so a vessel crossing in front does not capture it.
#pragma once
#include <optional>
#include <vector>

#include "picking/pick.h"
#include "picking/polyline.h"
#include "picking/recentre.h"

namespace picking {

struct TraceOptions {
  PickOptions pick;  // per ray: nothing-visible floor, derivative scale, zero band
  // A candidate continues the trace when its distance from the previous point is at most
  // continuityMm + depthSlope * (that point's distance from the new ray): the ray's own
  // sideways step plus a depth change of up to depthSlope times it (a vessel turning away).
  double continuityMm = 4.0;
  double depthSlope = 2.0;
  // Rays without a continuing candidate are bridged while they stay within maxGapMm of the
  // last point (sideways); a ray farther than that ends the trace.
  double maxGapMm = 8.0;
  double thinningMm = 1.0;   // curve points at least this far apart
  double smoothingMm = 2.0;  // Gaussian sigma along the curve's arc length
  bool recentre = true;      // move curve points onto the visible structure's axis
  RecentreOptions recentring;
};

enum class TraceStatus {
  NotStarted,  // no ray of the stroke has shown anything yet
  Tracing,     // the last ray continued the trace
  Bridging,    // the last ray(s) had no continuing candidate; within the gap bound
  Ended,       // a gap longer than maxGapMm: the structure was lost, later rays are ignored
};
const char* traceStatusText(TraceStatus status);

struct TraceStep {
  std::optional<Vec3> point;  // this ray's point on the traced structure
  TraceStatus status = TraceStatus::NotStarted;
  int candidates = 0;         // visible intervals on this ray
  bool largestJump = false;   // the point is plain WYSIWYP's pick too (false at a crossing)
};

// The candidates of one ray: WYSIWYP's intervals with a jump of at least the floor (none
// when the ray misses the volume or its final opacity is below the floor), front to back.
std::vector<Interval> visibleIntervals(const Picker& picker, const Ray& ray, const PickOptions& options);

// One stroke. The Picker (and its voxels) must outlive the Tracer.
class Tracer {
 public:
  explicit Tracer(const Picker& picker, TraceOptions options = {});
  TraceStep add(const Ray& ray);
  TraceStatus status() const { return status_; }
  // One entry per ray added, in stroke order: the accepted point or nothing.
  const std::vector<std::optional<Vec3>>& points() const { return points_; }
  // The accepted points thinned, smoothed and (optionally) recentred; empty with fewer than
  // two distinct points.
  Polyline curve() const;

 private:
  const Picker& picker_;
  TraceOptions options_;
  IndexFrame frame_;
  TraceStatus status_ = TraceStatus::NotStarted;
  std::vector<std::optional<Vec3>> points_;
  Polyline accepted_;
};

// The whole stroke at once (what sightline-cli trace runs).
struct TraceResult {
  std::vector<std::optional<Vec3>> points;
  Polyline curve;
  TraceStatus status = TraceStatus::NotStarted;
};
TraceResult trace(const Picker& picker, const std::vector<Ray>& rays, const TraceOptions& options = {});

}  // namespace picking
