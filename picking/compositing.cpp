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

double compositeFixedPoint(const std::vector<unsigned short>& opacity15, std::vector<double>& accumulated,
                           std::vector<double>* contribution) {
  const std::size_t n = opacity15.size();
  accumulated.resize(n);
  if (contribution) contribution->assign(n, 0.0);
  unsigned remaining = 0x7fff, white = 0;
  double a = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const unsigned alpha = opacity15[k];
    if (remaining >= 0xff && alpha != 0) {
      // The colour of a white sample, (0x7fff * alpha + 0x7fff) >> 15, weighted by what
      // remains, each product rounded up as VTK does.
      white += ((((0x7fffu * alpha + 0x7fffu) >> 15) * remaining) + 0x7fffu) >> 15;
      remaining = (remaining * ((~alpha) & 0x7fffu) + 0x7fffu) >> 15;
      const double next = std::min(white, 0x7fffu) / 32767.0;
      if (contribution) (*contribution)[k] = next - a;
      a = next;
    }
    accumulated[k] = a;
  }
  return a;
}

}  // namespace picking
