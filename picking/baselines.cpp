#include "picking/baselines.h"

#include <cmath>

namespace picking {

int firstHitSample(const std::vector<double>& opacity) { return firstSampleAbove(opacity, 0.0); }

int firstSampleAbove(const std::vector<double>& values, double limit) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (values[k] > limit) return static_cast<int>(k);
  return -1;
}

// Strict comparisons keep the front-most of equal values.
int maxValueSample(const std::vector<double>& value) {
  int best = -1;
  for (std::size_t k = 0; k < value.size(); ++k)
    if (!std::isnan(value[k]) && (best < 0 || value[k] > value[best])) best = static_cast<int>(k);
  return best;
}

int maxContributionSample(const std::vector<double>& contribution) {
  int best = -1;
  double most = 0;
  for (std::size_t k = 0; k < contribution.size(); ++k)
    if (contribution[k] > most) {
      most = contribution[k];
      best = static_cast<int>(k);
    }
  return best;
}

}  // namespace picking
