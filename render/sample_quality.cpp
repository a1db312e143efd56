#include "render/sample_quality.h"

#include <algorithm>
#include <cmath>

namespace render {

double sampleDistanceFactor(Quality quality) {
  switch (quality) {
    case Quality::Fast: return 2.0;
    case Quality::Normal: return 1.0;
    case Quality::High: return 0.5;
  }
  return 1.0;
}

double sampleDistanceMm(Quality quality, double minSpacingMm) { return minSpacingMm * sampleDistanceFactor(quality); }

std::optional<Quality> qualityOf(double distanceMm, double minSpacingMm) {
  for (Quality q : kQualities) {
    const double expected = sampleDistanceMm(q, minSpacingMm);
    if (std::abs(distanceMm - expected) <= 1e-9 * std::max(std::abs(expected), std::abs(distanceMm))) return q;
  }
  return std::nullopt;
}

}  // namespace render
