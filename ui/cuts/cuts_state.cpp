#include "ui/cuts/cuts_state.h"

namespace ui {
namespace {
bool same(const core::Vec3& a, const core::Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
}  // namespace

bool CutsState::operator==(const CutsState& o) const {
  if (clipPlane.has_value() != o.clipPlane.has_value() || markerLps.has_value() != o.markerLps.has_value())
    return false;
  if (clipPlane && !(same(clipPlane->pointLps, o.clipPlane->pointLps) && same(clipPlane->normal, o.clipPlane->normal)))
    return false;
  if (markerLps && !same(*markerLps, *o.markerLps)) return false;
  return frameOfReferenceUid == o.frameOfReferenceUid && cropIndex == o.cropIndex && scissors == o.scissors &&
         surfaces == o.surfaces;
}

}  // namespace ui
