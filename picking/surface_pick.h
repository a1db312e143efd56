// The pick of a ray that crosses a surface (the paper's section 4.4): the volume's samples
// and the surface crossings composited in one depth order, every method applied to both.
// Picker::pick hands over here only when the ray crosses a surface; without one the volume
// path runs unchanged (docs/picking.md, "Surfaces").
#pragma once
#include <vector>

#include "picking/pick.h"
#include "picking/ray_clip.h"
#include "picking/sampling.h"
#include "picking/surface.h"

namespace picking {

// crossings: crossSurfaces()'s, front to back, not empty. Throws std::invalid_argument as
// Picker::pick does for a sample distance far too small for the volume.
PickResult pickWithSurfaces(const Scene& scene, const IndexFrame& frame, const SampleClassifier& classifier,
                            const Ray& ray, const PickOptions& options,
                            const std::vector<SurfaceCrossing>& crossings);

}  // namespace picking
