// The geometry of a voxel grid in DICOM patient coordinates (LPS, mm): the one description
// io's volumes, picking's views, the phantom generator and the MPR panes all use.
//
//   lps(i,j,k) = originLps + direction * (spacingMm .* (i,j,k))
//
// Voxel centres sit at integer indices; continuous indices are allowed. direction is
// row-major and its columns are the LPS directions of the i, j, k axes; they need not be
// orthogonal (gantry tilt is carried as a shear of the k column, see docs/io.md).
#pragma once
#include <array>
#include <cstdint>

#include "core/vec3.h"

namespace core {

// Row-major 4x4 homogeneous matrix.
using Mat4 = std::array<double, 16>;

struct Grid {
  std::array<int64_t, 3> dims{0, 0, 0};
  Vec3 spacingMm{1, 1, 1};
  Vec3 originLps{0, 0, 0};
  Mat3 direction = kIdentity3;

  int64_t voxelCount() const { return dims[0] * dims[1] * dims[2]; }

  Vec3 indexToLps(double i, double j, double k) const {
    return originLps + mul(direction, {spacingMm.x * i, spacingMm.y * j, spacingMm.z * k});
  }
  Vec3 indexToLps(const Vec3& ijk) const { return indexToLps(ijk.x, ijk.y, ijk.z); }
  // Continuous index of an LPS point; NaN components when the direction matrix is singular.
  Vec3 lpsToIndex(const Vec3& lps) const;

  // The same mapping as a matrix, [direction * diag(spacingMm) | originLps]: the 3x3 part is
  // the LPS step of one index along each axis (column c for axis c).
  Mat4 indexToLpsMatrix() const;

  // The eight voxel centres at the extremes, corner c at index ((c&1) ? di-1 : 0,
  // (c&2) ? dj-1 : 0, (c&4) ? dk-1 : 0).
  std::array<Vec3, 8> cornersLps() const;
  Vec3 centreLps() const { return indexToLps({0.5 * (dims[0] - 1), 0.5 * (dims[1] - 1), 0.5 * (dims[2] - 1)}); }
  // Axis-aligned LPS box around the corners: xmin, xmax, ymin, ymax, zmin, zmax.
  std::array<double, 6> boundsLps() const;
};

}  // namespace core
