#include "picking/compositing.h"

#include <algorithm>

namespace picking {

double composite(const std::vector<double>& opacity, std::vector<double>& accumulated,
                 std::vector<double>* contribution) {
  const std::size_t n = opacity.size();
  accumulated.resize(n);
  if (contribution) contribution->resize(n);
  double a = 0.0, t = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double share = t * opacity[k];
    a = std::min(1.0, a + share);
    t *= 1.0 - opacity[k];
    accumulated[k] = a;
    if (contribution) (*contribution)[k] = share;
  }
  return a;
}

}  // namespace picking
