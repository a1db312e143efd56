#include "picking/pick.h"

namespace picking {
namespace {

struct MethodName {
  Method method;
  const char* name;
};
constexpr MethodName kMethodNames[] = {
    {Method::Wysiwyp, "wysiwyp"},   {Method::FirstHit, "first-hit"}, {Method::Threshold, "threshold"},
    {Method::Isovalue, "isovalue"}, {Method::MaxValue, "max-value"}, {Method::MaxContribution, "max-contribution"},
};

}  // namespace

const char* methodName(Method m) {
  for (const auto& e : kMethodNames)
    if (e.method == m) return e.name;
  return "wysiwyp";
}

std::optional<Method> methodFromName(const std::string& name) {
  for (const auto& e : kMethodNames)
    if (name == e.name) return e.method;
  return std::nullopt;
}

const char* missReasonText(MissReason r) {
  switch (r) {
    case MissReason::None: return "";
    case MissReason::MissesVolume: return "ray misses the volume";
    case MissReason::NothingVisible: return "nothing visible along this ray";
    case MissReason::ThresholdNotReached: return "threshold not reached";
  }
  return "";
}

PickResult pick(const Scene& scene, const Ray& ray, const PickOptions& options) {
  return Picker(scene).pick(ray, options);
}

}  // namespace picking
