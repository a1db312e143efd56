// The one linear map from what a volume's voxels hold to its data values.
#pragma once

namespace picking {

// value = voxel * slope + intercept (slope > 0): the voxels (stored integers) mapped to the
// data values (HU for CT) that transfer functions, picks and profiles are in.
struct Rescale {
  double slope = 1, intercept = 0;
  double value(double voxel) const { return voxel * slope + intercept; }
  double voxel(double value) const { return (value - intercept) / slope; }
  bool identity() const { return slope == 1 && intercept == 0; }
};

}  // namespace picking
