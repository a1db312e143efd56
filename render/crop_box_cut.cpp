#include "render/crop_box_cut.h"

#include <algorithm>
#include <cmath>

#include "render/plane_outline.h"

namespace render {

using core::Vec3;

namespace {
double component(const Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
}  // namespace

CropBoxCut cropBoxCut(const core::Grid& grid, const std::array<double, 6>& box, const Vec3& pointLps,
                      const Vec3& normalLps) {
  // The box as a grid of 2 x 2 x 2 "voxel centres" at its corners: the plane's cut with it.
  core::Grid corners = grid;
  corners.dims = {2, 2, 2};
  corners.originLps = grid.indexToLps(box[0], box[2], box[4]);
  corners.spacingMm = {std::max(box[1] - box[0], 1e-9) * grid.spacingMm.x,
                       std::max(box[3] - box[2], 1e-9) * grid.spacingMm.y,
                       std::max(box[5] - box[4], 1e-9) * grid.spacingMm.z};
  CropBoxCut cut;
  cut.cornersLps = planeBoxOutline(corners, pointLps, normalLps);
  const size_t n = cut.cornersLps.size();
  std::vector<Vec3> index;
  for (const Vec3& p : cut.cornersLps) index.push_back(grid.lpsToIndex(p));
  // Each edge lies in one face: the one both its ends are nearest to (in voxels).
  for (size_t i = 0; i < n; ++i) {
    const Vec3 &a = index[i], &b = index[(i + 1) % n];
    int best = 0;
    double bestOff = 1e300;
    for (int face = 0; face < 6; ++face) {
      const int axis = face / 2;
      const double value = box[size_t(face)];
      const double off = std::max(std::abs(component(a, axis) - value), std::abs(component(b, axis) - value));
      if (off < bestOff) {
        bestOff = off;
        best = face;
      }
    }
    cut.edgeFace.push_back(best);
  }
  return cut;
}

std::array<double, 6> movedFaces(const core::Grid& grid, const std::array<double, 6>& box,
                                 const std::vector<int>& faces, const Vec3& pointLps) {
  const Vec3 ijk = grid.lpsToIndex(pointLps);
  std::array<double, 6> out = box;
  for (int face : faces) {
    const int axis = face / 2;
    const double hi = double(grid.dims[size_t(axis)] - 1);
    const double t = component(ijk, axis);
    if (!std::isfinite(t)) continue;
    if (face % 2 == 0) out[size_t(face)] = std::clamp(t, 0.0, out[size_t(face + 1)]);
    else out[size_t(face)] = std::clamp(t, out[size_t(face - 1)], hi);
  }
  return out;
}

}  // namespace render
