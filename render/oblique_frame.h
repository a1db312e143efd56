// Double-oblique MPR geometry: the orientation of the three MPR planes about the crosshair
// centre. Dragging a crosshair line in one pane rotates the other two planes about that
// pane's normal; the three normals stay mutually orthogonal, the pane itself does not turn.
// Standard library only; each pane's image is a render::SlicePlane built from it.
#pragma once
#include <array>

#include "render/slice_plane.h"

namespace render {

enum class MprPane { Axial = 0, Coronal = 1, Sagittal = 2 };

class ObliqueFrame {
 public:
  ObliqueFrame();  // the patient axes
  // Given axes, as a session file holds them (per pane, render::MprPane order); throws
  // std::invalid_argument unless they are orthonormal (to 1e-6) and each up lies in its plane.
  ObliqueFrame(const std::array<Vec3, 3>& normals, const std::array<Vec3, 3>& ups);

  // A pane's normal (away from the viewer, as SlicePlane) and up. At reset: the radiological
  // patient planes (axial (0,0,1) with anterior up, coronal (0,1,0) and sagittal (-1,0,0)
  // with superior up).
  const Vec3& normal(MprPane pane) const { return normals_[index(pane)]; }
  const Vec3& up(MprPane pane) const { return ups_[index(pane)]; }

  // Rotates the two other panes' planes by angleDeg about `pane`'s normal (counter-clockwise
  // as seen in that pane). Re-orthonormalised, so many small drags do not drift.
  void rotate(MprPane pane, double angleDeg);
  void reset();
  bool oblique() const;  // not the patient axes
  bool operator==(const ObliqueFrame& o) const;  // exactly the same axes
  bool operator!=(const ObliqueFrame& o) const { return !(*this == o); }

  // The pane's plane through the crosshair centre.
  SlicePlane plane(MprPane pane, const Vec3& centreLps, int width, int height, double pixelMm) const;
  // In `pane`, the direction of the line where `other`'s plane cuts it (the crosshair line
  // of `other`), unit, in LPS.
  Vec3 lineDirection(MprPane pane, MprPane other) const;

 private:
  static size_t index(MprPane pane) { return static_cast<size_t>(pane); }
  std::array<Vec3, 3> normals_, ups_;
};

// Rotation of v by angleDeg about the unit axis (right-handed, Rodrigues).
Vec3 rotated(const Vec3& v, const Vec3& unitAxis, double angleDeg);

}  // namespace render
