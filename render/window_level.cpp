#include "render/window_level.h"

#include <algorithm>
#include <cstdint>

#include "io/volume.h"

namespace render {

const std::vector<WindowLevelPreset>& ctWindowLevelPresets() {
  // Common radiology values (W/L in HU).
  static const std::vector<WindowLevelPreset> presets{
      {"brain", {80, 40}},
      {"bone", {1800, 400}},
      {"lung", {1500, -600}},
      {"abdomen", {400, 50}},
  };
  return presets;
}

WindowLevel defaultWindowLevel(const io::Volume& volume) {
  if (volume.modality == "CT") return ctWindowLevelPresets()[3].windowLevel;
  const int64_t count = volume.voxelCount();
  if (count <= 0) return {};
  // A strided sample of at most ~1M voxels is enough for percentiles and stays fast on 512^3.
  const int64_t stride = std::max<int64_t>(1, count / (1 << 20));
  std::vector<float> sample;
  sample.reserve(static_cast<size_t>(count / stride + 1));
  for (int64_t i = 0; i < count; i += stride) {
    sample.push_back(static_cast<float>(volume.valueAt(i)));
  }
  auto percentile = [&sample](double q) {
    auto nth = sample.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(sample.size() - 1));
    std::nth_element(sample.begin(), nth, sample.end());
    return static_cast<double>(*nth);
  };
  const double low = percentile(0.01);
  const double high = percentile(0.99);
  if (high <= low) return {1, low};  // constant data: any window shows it as mid grey
  return {high - low, 0.5 * (high + low)};
}

}  // namespace render
