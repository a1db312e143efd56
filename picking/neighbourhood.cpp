// pickAtPixel: the pixel's ray, optionally stabilised by a bundle of neighbouring rays.
#include <algorithm>
#include <cmath>
#include <vector>

#include "picking/pick.h"

namespace picking {
namespace {

double median(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + mid));
  return m;
}

}  // namespace

PickResult pickAtPixel(const Picker& picker, const Camera& camera, int widthPx, int heightPx, double xPx,
                       double yPx, const PickOptions& options) {
  const int k = std::max(1, options.neighbourhoodSize);
  const PickResult centre = picker.pick(rayThroughPixel(camera, widthPx, heightPx, xPx, yPx), options);
  if (k == 1) return centre;

  PickOptions single = options;
  single.wantProfile = false;
  std::vector<PickResult> hits;
  if (centre.hit) hits.push_back(centre);
  const double half = 0.5 * (k - 1);
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) {
      const double dx = (i - half) * options.neighbourhoodSpacingPx, dy = (j - half) * options.neighbourhoodSpacingPx;
      if (dx == 0 && dy == 0) continue;  // the centre ray, already cast
      PickResult r = picker.pick(rayThroughPixel(camera, widthPx, heightPx, xPx + dx, yPx + dy), single);
      if (r.hit) hits.push_back(std::move(r));
    }
  const int rays = k * k;
  if (hits.empty()) {
    PickResult none = centre;
    none.neighbourhoodRays = rays;
    return none;
  }

  // Neighbouring rays are nearly parallel, so hits are compared by depth along their ray:
  // inliers lie within 3 scaled median absolute deviations of the median depth, but never
  // closer than two sample distances (one surface seen by neighbouring rays legitimately
  // spreads by about that much; a slanted one by more, which the deviation absorbs).
  std::vector<double> depth;
  for (const auto& h : hits) depth.push_back(h.s);
  const double mid = median(depth);
  std::vector<double> distance;
  for (double s : depth) distance.push_back(std::abs(s - mid));
  const double tolerance = std::max(2.0 * picker.scene().sampleDistanceMm, 3.0 * 1.4826 * median(distance));

  int inliers = 0, nearest = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (distance[i] <= tolerance) ++inliers;
    if (distance[i] < distance[nearest]) nearest = static_cast<int>(i);
  }
  const bool centreIsInlier = centre.hit && distance[0] <= tolerance;
  PickResult out = centreIsInlier ? centre : hits[nearest];
  out.neighbourhoodRays = rays;
  out.neighbourhoodInliers = inliers;
  return out;
}

}  // namespace picking
