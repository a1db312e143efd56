// One plane geometry for every oblique image Sightline shows or writes: the picked plane,
// `sightline-cli reslice`, and (as they move onto it) the MPR panes and the slice in the 3D
// view. Standard library only, so the geometry is tested without VTK.
//
// The image is what a viewer looking along `normal` sees: pixel (col, row) has its centre at
//   centre + (col - (width-1)/2) * pixelMm * right - (row - (height-1)/2) * pixelMm * up,
// row 0 at the top, right = normal x up. With normal = the DVR's viewing direction this is
// the picked plane as seen in the 3D view; normal (0,0,1), (0,1,0) and (-1,0,0) give the
// radiological axial, coronal and sagittal views (docs/mpr.md).
#pragma once
#include <optional>

#include "core/vec3.h"

namespace render {

using core::Vec3;

struct SlicePlane {
  Vec3 centreLps;           // lies on the plane; the image's centre
  Vec3 normalLps{0, 0, 1};  // unit, pointing away from the viewer
  Vec3 rightLps{1, 0, 0};   // unit, image columns increase along it
  Vec3 upLps{0, -1, 0};     // unit, image rows decrease along it
  double pixelMm = 1;
  int width = 256, height = 256;

  // The centre of pixel (col, row) in LPS; continuous (pixel centres at integers).
  Vec3 pixelToLps(double col, double row) const;
  // (col, row) of the foot of lps on the plane (its offset along the normal is dropped).
  void lpsToPixel(const Vec3& lps, double& col, double& row) const;
  double offsetAlongNormal(const Vec3& lps) const { return dot(lps - centreLps, normalLps); }
};

// The default up: superior, unless the normal is nearest to the superior-inferior axis (an
// axial-like plane), then anterior — the radiological up of the patient plane the normal is
// closest to. Ties go to the earlier of x, y, z.
Vec3 defaultUp(const Vec3& unitNormalLps);

// The plane through point, perpendicular to normal, with up's projection onto the plane
// pointing up in the image (defaultUp when up is empty). Throws std::invalid_argument (the
// message names what is wrong) for a zero or non-finite normal or up, an up within 1 degree
// of the normal, a size outside 1..kMaxSlicePixels or a pixel size that is not positive.
constexpr int kMaxSlicePixels = 4096;
SlicePlane makeSlicePlane(const Vec3& pointLps, const Vec3& normalLps, const std::optional<Vec3>& upLps,
                          int width, int height, double pixelMm);

// The same plane moved by distanceMm along its normal (scrolling a pane).
SlicePlane movedAlongNormal(const SlicePlane& plane, double distanceMm);

}  // namespace render
