#include "picking/pick.h"

namespace picking {
const char* methodName(Method) { return "wysiwyp"; }
std::optional<Method> methodFromName(const std::string&) { return std::nullopt; }
const char* missReasonText(MissReason) { return ""; }
PickResult pick(const Scene&, const Ray&, const PickOptions&) { return {}; }
}  // namespace picking
