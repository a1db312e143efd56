// Scissors (issue 23): a closed polygon drawn on the 3D view, extruded along the view, that
// cuts the volume away inside it (or outside it). A general polygon, not a set of clip
// half-spaces: a point is cut when its projection onto the polygon's plane (along the view
// for a parallel camera, through the eye for a perspective one) lies inside the polygon
// (even-odd rule), so every pixel inside the drawn outline loses the volume along its ray,
// whatever the camera does afterwards. The renderer (render/scissors_shader) and the picker
// (sampling.cpp) apply this same test to every sample; like the cropping box and clip
// planes it cuts the volume only, never the surfaces. Standard library only.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "picking/ray.h"

namespace picking {

struct ScissorsCut {
  // The polygon's plane: through originLps, spanned by the unit, orthogonal uAxis and vAxis;
  // its normal uAxis x vAxis is the extrusion direction.
  Vec3 originLps;
  Vec3 uAxis{1, 0, 0}, vAxis{0, 1, 0};
  // Perspective: the eye; points are projected through it (points at or behind the eye's
  // plane are never inside). nullopt: parallel extrusion along the normal.
  std::optional<Vec3> eyeLps;
  std::vector<std::array<double, 2>> polygonMm;  // (u, v) on the plane, at least 3, closed implicitly
  bool cutInside = true;                          // false: cut away everything outside
  bool operator==(const ScissorsCut& o) const;
  bool operator!=(const ScissorsCut& o) const { return !(*this == o); }
};

// Whether (u, v) lies inside the polygon (even-odd crossings of a ray towards +u).
bool insidePolygon(const std::vector<std::array<double, 2>>& polygon, double u, double v);

// The projection of pLps onto the cut's plane in (u, v); false when it has none (behind the eye).
bool projectOntoCut(const ScissorsCut& cut, Vec3 pLps, double& u, double& v);

// Whether one cut removes pLps, and whether any of them does.
bool cutAway(const ScissorsCut& cut, Vec3 pLps);
bool cutAway(const std::vector<ScissorsCut>& cuts, Vec3 pLps);

}  // namespace picking
