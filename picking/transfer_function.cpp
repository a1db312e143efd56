#include "picking/transfer_function.h"

#include <algorithm>

namespace picking {

double PiecewiseLinear::operator()(double x) const {
  if (points.empty()) return 0.0;
  if (!(x > points.front()[0])) return points.front()[1];  // also maps NaN to the first value
  if (x >= points.back()[0]) return points.back()[1];
  // First point strictly to the right of x; x lies in [it-1, it).
  const auto it = std::upper_bound(points.begin(), points.end(), x,
                                   [](double v, const std::array<double, 2>& p) { return v < p[0]; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double width = b[0] - a[0];
  if (!(width > 0)) return b[1];
  return a[1] + (x - a[0]) / width * (b[1] - a[1]);
}

PiecewiseLinear scalarInVoxelUnits(const PiecewiseLinear& f, const Rescale& r) {
  PiecewiseLinear out = f;
  for (auto& p : out.points) p[0] = r.voxel(p[0]);
  return out;
}

PiecewiseLinear gradientInVoxelUnits(const PiecewiseLinear& f, const Rescale& r) {
  PiecewiseLinear out = f;
  for (auto& p : out.points) p[0] /= r.slope;
  return out;
}

std::vector<std::array<double, 4>> colorInVoxelUnits(const std::vector<std::array<double, 4>>& color, const Rescale& r) {
  std::vector<std::array<double, 4>> out = color;
  for (auto& c : out) c[0] = r.voxel(c[0]);
  return out;
}

}  // namespace picking
