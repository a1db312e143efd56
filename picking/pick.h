// The picking service: one entry point for WYSIWYP and every baseline.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "picking/ray.h"
#include "picking/scene.h"

namespace picking {

enum class Method { Wysiwyp, FirstHit, Threshold, Isovalue, MaxValue, MaxContribution };
enum class Position { Front, Centre };
enum class MissReason { None, MissesVolume, NothingVisible, ThresholdNotReached };

const char* methodName(Method m);           // "wysiwyp", "first-hit", ...
std::optional<Method> methodFromName(const std::string& name);
const char* missReasonText(MissReason r);   // "ray misses the volume", ...

struct PickOptions {
  Method method = Method::Wysiwyp;
  Position position = Position::Centre;
  double thresholdOpacity = 0.5;   // accumulated-opacity threshold
  double isovalueOpacity = 0.05;   // per-sample opacity (vtkVolumePicker's default)
  double nothingVisibleFloor = 0.02;  // final A or best jump below this: nothing visible
  bool wantProfile = false;
  // WYSIWYP only: every interval of the ray in PickResult::intervals (the trace's candidates).
  bool wantIntervals = false;
  // WYSIWYP's derivative scale: A' and A'' by central differences over +-N samples, i.e.
  // at N * sampleDistanceMm. 1 = plain differences; raise for noisy data (docs/picking.md).
  int derivativeScaleSteps = 1;
  // |A''| up to this fraction of the ray's largest |A''| counts as zero (plateaus, noise).
  double zeroBandRelative = 1e-3;
  // Neighbourhood rays (pickAtPixel only): size x size rays spacingPx apart around the
  // pixel, outliers rejected; 1 = the pixel's ray alone.
  int neighbourhoodSize = 1;
  double neighbourhoodSpacingPx = 1.0;
};

struct Interval {
  double s0 = 0, s1 = 0;  // ray parameters (mm from the ray origin)
  double jump = 0;
  int surface = -1;  // a surface crossing (s0 == s1): its index in Scene::surfaces; -1: volume
};

// WYSIWYP's accumulated-opacity curve (wysiwyp_intervals.h): point 0 is A = 0 half a step
// before the first sample, point j is A after sample j-1 half a step past it, and a last
// point repeats the final A one step later. s is the ray parameter (mm) of each point.
struct Profile {
  std::vector<double> s, A, dA, ddA;  // per curve point
  std::vector<Interval> intervals;
  int chosen = -1;
};

struct PickResult {
  bool hit = false;
  MissReason reason = MissReason::None;
  Vec3 positionLps;     // what the method places
  double s = 0;         // ray parameter of positionLps (mm)
  // WYSIWYP only:
  Vec3 frontLps, centreLps, backLps;
  double sFront = 0, sCentre = 0, sBack = 0;
  double jump = 0, runnerUpJump = 0;
  double confidence = 0;  // 1 - runnerUp/jump: 1 = clear-cut, 0 = a tie
  double finalOpacity = 0;  // accumulated opacity where the ray leaves the volume
  double sEnter = 0, sExit = 0;  // clipped ray segment
  double maxValue = 0;           // largest finite data value sampled (NaN if none)
  double sMaxValue = 0;          // where it was sampled (front-most of equals)
  int samples = 0;               // samples taken along the segment
  int neighbourhoodRays = 0, neighbourhoodInliers = 0;  // pickAtPixel with a neighbourhood
  std::optional<Profile> profile;
  std::vector<Interval> intervals;  // with wantIntervals: all of WYSIWYP's, front to back
  // What was picked: the volume, or a surface crossing (Scene::surfaces[surface], its
  // triangle; positionLps on the triangle, front = centre = back). docs/picking.md, "Surfaces".
  enum class Kind { Volume, Surface };
  Kind kind = Kind::Volume;
  int surface = -1, triangle = -1;
  int surfaceCrossings = 0;  // crossings of the ray with the scene's surfaces
};

// Prepares a scene once (geometry, opacity table) for many picks; the voxels are not
// copied and must outlive the Picker. Throws std::invalid_argument for a scene that cannot
// be sampled (no voxels, non-positive sample distance or spacing, singular direction).
class Picker {
 public:
  explicit Picker(const Scene& scene);
  PickResult pick(const Ray& ray, const PickOptions& options = {}) const;
  const Scene& scene() const { return scene_; }

 private:
  Scene scene_;
  struct Prepared;
  std::shared_ptr<const Prepared> prepared_;
};

// One-off pick (prepares the scene each call; use Picker for many rays).
PickResult pick(const Scene& scene, const Ray& ray, const PickOptions& options = {});

// The GUI's pick: the ray through pixel (xPx, yPx) (see rayThroughPixel), or with
// options.neighbourhoodSize > 1 a k x k bundle around it whose hits are filtered for
// outliers by depth; returns the centre ray's result if it is an inlier, else the inlier
// nearest the bundle's median depth (docs/picking.md, "Neighbourhood rays").
PickResult pickAtPixel(const Picker& picker, const Camera& camera, int widthPx, int heightPx, double xPx,
                       double yPx, const PickOptions& options = {});

}  // namespace picking
