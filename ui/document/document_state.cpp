#include "ui/document/document_state.h"

#include "ui/rendering/tf_file.h"

namespace ui {
namespace {

bool same(const core::Vec3& a, const core::Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

template <size_t N>
bool same(const std::array<core::Vec3, N>& a, const std::array<core::Vec3, N>& b) {
  for (size_t i = 0; i < N; ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

bool same(const picking::Polyline& a, const picking::Polyline& b) { return samePoints(a, b); }

bool same(const markups::Point& a, const markups::Point& b) {
  return a.label == b.label && same(a.positionLps, b.positionLps) && a.description == b.description &&
         a.frameOfReferenceUid == b.frameOfReferenceUid;
}
bool same(const markups::Line& a, const markups::Line& b) {
  return a.name == b.name && same(a.pointsLps, b.pointsLps) && a.frameOfReferenceUid == b.frameOfReferenceUid;
}
bool same(const markups::Angle& a, const markups::Angle& b) {
  return a.name == b.name && same(a.pointsLps, b.pointsLps) && a.frameOfReferenceUid == b.frameOfReferenceUid;
}
bool same(const markups::Curve& a, const markups::Curve& b) {
  return a.name == b.name && same(a.pointsLps, b.pointsLps) && a.frameOfReferenceUid == b.frameOfReferenceUid;
}

template <class T>
bool sameList(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

}  // namespace

bool samePoints(const picking::Polyline& a, const picking::Polyline& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

markups::Document markupsIn(const DocumentState& state, const std::string& frameOfReferenceUid) {
  const auto in = [&frameOfReferenceUid](const std::string& placedIn) {
    return placedIn.empty() || placedIn == frameOfReferenceUid;
  };
  markups::Document d;
  for (const markups::Point& p : state.picks)
    if (in(p.frameOfReferenceUid)) d.points.push_back(p);
  for (const markups::Line& l : state.lines)
    if (in(l.frameOfReferenceUid)) d.lines.push_back(l);
  for (const markups::Angle& a : state.angles)
    if (in(a.frameOfReferenceUid)) d.angles.push_back(a);
  if (state.curve.size() >= 2 && in(state.curveFrameOfReference))
    d.curves.push_back({"Trace", state.curve, state.curveFrameOfReference});
  for (const markups::Curve& c : state.otherCurves)
    if (in(c.frameOfReferenceUid)) d.curves.push_back(c);
  return d;
}

bool RenderingChoice::operator==(const RenderingChoice& o) const {
  return sameTransferFunction(tf, o.tf) && gradientOpacity == o.gradientOpacity &&
         sampleDistanceMm == o.sampleDistanceMm && blend == o.blend;
}

bool DocumentState::operator==(const DocumentState& o) const {
  return sameList(picks, o.picks) && picksHow == o.picksHow && sameList(lines, o.lines) && sameList(angles, o.angles) &&
         same(curve, o.curve) && curveFrameOfReference == o.curveFrameOfReference &&
         sameList(otherCurves, o.otherCurves) && rendering == o.rendering && slabs == o.slabs && oblique == o.oblique &&
         segments == o.segments &&
         cuts == o.cuts;
}

}  // namespace ui
