// The crop box (continuous voxel indices {imin, imax, jmin, jmax, kmin, kmax}, as
// picking::Scene::croppingIndex) where an MPR pane's plane cuts it: the polygon the pane
// draws, which face of the box each of its edges lies on (an edge dragged moves that face,
// a corner the two faces meeting there), and the box with faces moved to a point.
// Standard library only.
#pragma once
#include <array>
#include <vector>

#include "core/grid.h"
#include "core/vec3.h"

namespace render {

// The crop box's colour, in the 3D view and the panes: orange, no pane's or measurement's.
constexpr double kCropColour[3] = {1.0, 0.55, 0.1};

// Faces are numbered as the box's entries: 2 * axis + (0 low, 1 high).
struct CropBoxCut {
  std::vector<core::Vec3> cornersLps;  // in order around the polygon (3 to 6); empty: missed
  std::vector<int> edgeFace;           // edge i joins corner i and corner i + 1 (mod n)
};

CropBoxCut cropBoxCut(const core::Grid& grid, const std::array<double, 6>& box, const core::Vec3& pointLps,
                      const core::Vec3& normalLps);

// The box with each face in `faces` moved to the point's index coordinate along its axis,
// kept inside the volume's voxel centres [0, dims - 1] and never past its opposite face.
std::array<double, 6> movedFaces(const core::Grid& grid, const std::array<double, 6>& box,
                                 const std::vector<int>& faces, const core::Vec3& pointLps);

}  // namespace render
