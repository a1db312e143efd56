// Where and with which camera a click in the 3D view happened, and the "same spot" test that
// turns a second click on a picked point into hide/show of the volume instead of a new pick.
#pragma once
#include "picking/ray.h"

namespace render {

struct ClickSpot {
  double xLogical = 0, yLogical = 0;  // Qt logical pixels from the view's top-left
  picking::Camera camera;
};

// A second click within this many logical pixels of the last one, camera unchanged.
constexpr double kSameSpotPx = 3.0;

// Position, focal point, view up (within 1e-6 mm), view angle, projection and parallel
// scale: any camera move, however small, makes a click a new pick.
bool sameCamera(const picking::Camera& a, const picking::Camera& b);
bool sameSpot(const ClickSpot& a, const ClickSpot& b);

}  // namespace render
