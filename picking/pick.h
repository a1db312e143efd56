// The picking service: one entry point for WYSIWYP and every baseline.
#pragma once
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
  double nothingVisibleFloor = 0.02;
  bool wantProfile = false;
};

struct Interval {
  double s0 = 0, s1 = 0;  // ray parameters (mm from the ray origin)
  double jump = 0;
};

struct Profile {
  std::vector<double> s, A, dA, ddA;  // per sample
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
  std::optional<Profile> profile;
};

PickResult pick(const Scene& scene, const Ray& ray, const PickOptions& options = {});

}  // namespace picking
