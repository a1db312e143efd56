// Scissors as clip planes, where that is exact (issue 23; for the CPU ray caster, which has no
// per-sample scissors test but clips rays by planes as the picker does): a cut of everything
// outside a convex outline keeps exactly the intersection of one half-space per edge, the
// plane through the edge and the eye (perspective) or along the extrusion (parallel). Cutting
// inside keeps a union, and a non-convex outline a non-convex prism: no set of clip planes
// keeps either, so those have none. Standard library only.
#pragma once
#include <optional>
#include <vector>

#include "picking/scene.h"

namespace picking {

// The planes keeping what the cut keeps (up to the outline's boundary and the eye itself), or
// nullopt when the cut is not of the outside of a convex outline.
std::optional<std::vector<ClipPlane>> keptByClipPlanes(const ScissorsCut& cut);

}  // namespace picking
