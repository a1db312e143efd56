#include "picking/opacity_table.h"

#include <algorithm>
#include <cmath>

namespace picking {

double correctOpacity(double alpha, double stepOverUnit) {
  if (!(alpha > 0)) return 0.0;
  if (alpha >= 1) return 1.0;
  return -std::expm1(stepOverUnit * std::log1p(-alpha));
}

OpacityTable::OpacityTable(const PiecewiseLinear& opacity, double stepOverUnit, VoxelType type) {
  if (opacity.points.empty()) return;
  x0_ = opacity.points.front()[0];
  const double span = opacity.points.back()[0] - x0_;
  int count = 16385;
  if (type == VoxelType::Int16 && span <= 65535) count = std::max(2, static_cast<int>(std::ceil(span)) + 1);
  const double step = span > 0 ? span / (count - 1) : 0.0;
  invStep_ = step > 0 ? 1.0 / step : 0.0;
  last_ = count - 1;
  entries_.assign(count + 1, 0.0);
  for (int i = 0; i < count; ++i)
    entries_[i] = correctOpacity(std::clamp(opacity(x0_ + i * step), 0.0, 1.0), stepOverUnit);
  entries_[count] = entries_[count - 1];  // lets the lookup read i + 1 at the top entry
}

}  // namespace picking
