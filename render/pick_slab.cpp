#include "render/pick_slab.h"

#include <cmath>
#include <stdexcept>

namespace render {

SlicePlane pickedPlane(const picking::PickResult& pick, const Vec3& viewDirectionLps,
                       const std::optional<Vec3>& cameraUpLps, int width, int height, double pixelMm) {
  if (!pick.hit) throw std::invalid_argument("nothing was picked");
  return makeSlicePlane(pick.positionLps, viewDirectionLps, cameraUpLps, width, height, pixelMm);
}

PlaneSlab slabFromPick(const SlicePlane& plane, const picking::PickResult& pick, SlabMode mode) {
  if (!pick.hit) throw std::invalid_argument("nothing was picked");
  const double front = plane.offsetAlongNormal(pick.frontLps), back = plane.offsetAlongNormal(pick.backLps);
  return {movedAlongNormal(plane, 0.5 * (front + back)), {std::abs(back - front), mode}};
}

}  // namespace render
