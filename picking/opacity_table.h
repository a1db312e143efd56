// Per-sample opacity as the renderer looks it up: the scalar-opacity transfer function
// tabulated on a uniform grid over its points, corrected for the step once per entry
// (as vtkOpenGLVolumeOpacityTable does) and interpolated linearly between entries.
#pragma once
#include <vector>

#include "picking/scene.h"

namespace picking {

// VTK's opacity correction for a step h against the unit distance u:
// 1 - (1 - a)^(h/u), via log1p/expm1 so tiny h/u keep their precision.
double correctOpacity(double alpha, double stepOverUnit);

class OpacityTable {
 public:
  OpacityTable() = default;
  // int16 data over a span of at most 65535 gets one entry per integer value.
  OpacityTable(const PiecewiseLinear& opacity, double stepOverUnit, VoxelType type);
  double operator()(double value) const {
    double t = (value - x0_) * invStep_;
    if (!(t > 0)) return entries_.front();  // also NaN: callers filter non-finite values first
    if (t >= last_) return entries_.back();
    const int i = static_cast<int>(t);
    const double f = t - i;
    return entries_[i] + f * (entries_[i + 1] - entries_[i]);
  }

 private:
  std::vector<double> entries_{0.0, 0.0};
  double x0_ = 0, invStep_ = 0, last_ = 0;
};

}  // namespace picking
