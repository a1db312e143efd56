// The one linear map from what a volume's voxels hold to its data values, shared by io (which
// sets it while loading), picking (the picker and the value sampler), render (the reslice and
// window/level) and reformat, so the arithmetic exists once.
#pragma once
#include <type_traits>

namespace core {

// value = voxel * slope + intercept: the voxels (stored integers) mapped to the data values
// (HU for CT) that transfer functions, picks, profiles and MPR images are in. Identity for
// float voxels, which hold the values themselves.
struct Rescale {
  double slope = 1, intercept = 0;
  double value(double voxel) const { return voxel * slope + intercept; }
  double voxel(double value) const { return (value - intercept) / slope; }
  bool identity() const { return slope == 1 && intercept == 0; }
  bool operator==(const Rescale& o) const { return slope == o.slope && intercept == o.intercept; }

  // Voxels to values in place (a reslice's or a ray's samples); NaN stays NaN.
  template <class It>
  void toValues(It first, It last) const {
    if (identity()) return;
    using T = typename std::decay<decltype(*first)>::type;
    for (; first != last; ++first) *first = static_cast<T>(value(*first));
  }
};

}  // namespace core
