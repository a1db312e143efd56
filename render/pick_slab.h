// The picked plane and "slab from pick": the plane through a WYSIWYP pick facing the viewer,
// and that plane widened into a slab that spans the pick's visible interval (front to back),
// so everything that made the clicked structure visible is inside the slab.
#pragma once
#include <optional>

#include "picking/pick.h"
#include "render/plane_reslice.h"
#include "render/slice_plane.h"

namespace render {

// The plane through the pick's position, normal = the viewing direction (away from the
// viewer), up = the camera's view-up when given (what was up on screen stays up), else the
// default up. Throws std::invalid_argument when the pick is not a hit.
SlicePlane pickedPlane(const picking::PickResult& pick, const Vec3& viewDirectionLps,
                       const std::optional<Vec3>& cameraUpLps, int width, int height, double pixelMm);

struct PlaneSlab {
  SlicePlane plane;
  Slab slab;
};

// The plane moved along its normal to the middle of the pick's front..back interval, with
// the interval's extent along the normal as the slab thickness. Throws
// std::invalid_argument when the pick is not a WYSIWYP hit.
PlaneSlab slabFromPick(const SlicePlane& plane, const picking::PickResult& pick, SlabMode mode);

}  // namespace render
