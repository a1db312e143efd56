// Moving a point to the centre of the visible structure's cross-section: the trace's picks
// lie on the ray's chord through a vessel, off its axis by however far the stroke missed it.
#pragma once
#include "picking/ray_clip.h"
#include "picking/scene.h"

namespace picking {

struct RecentreOptions {
  double maxRadiusMm = 30;  // a boundary farther than this in any direction: leave the point
  int directions = 16;      // radial directions over the full circle (even)
  int iterations = 3;
};

// The centre of the cross-section through pointLps perpendicular to tangent, where the
// structure is what the scene's TF shows at pointLps: the region whose scalar opacity stays
// above half of the point's. Radial boundaries are found with sub-step interpolation; for a
// circle the mean chord midpoint over evenly spread directions is half the offset to the
// centre, so each iteration moves by twice it (exact for a circle, converging for an
// ellipse). Returns pointLps unchanged where nothing is visible there or a boundary is
// missing within maxRadiusMm.
Vec3 recentre(const Scene& scene, const IndexFrame& frame, Vec3 pointLps, Vec3 tangent,
              const RecentreOptions& options = {});

}  // namespace picking
