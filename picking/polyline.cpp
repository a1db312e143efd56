#include "picking/polyline.h"

#include <algorithm>
#include <cmath>

namespace picking {

std::vector<double> arcLengths(const Polyline& line) {
  std::vector<double> s(line.size(), 0.0);
  for (size_t i = 1; i < line.size(); ++i) s[i] = s[i - 1] + norm(line[i] - line[i - 1]);
  return s;
}

double arcLength(const Polyline& line) { return line.empty() ? 0.0 : arcLengths(line).back(); }

namespace {

// Index i of the segment [i, i+1] holding arc length s, and the fraction along it.
size_t segmentAt(const std::vector<double>& cumulative, double s, double& frac) {
  const size_t n = cumulative.size();
  if (n < 2 || !(s > 0)) {
    frac = 0;
    return 0;
  }
  if (s >= cumulative.back()) {
    frac = 1;
    return n - 2;
  }
  const size_t i = static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin()) - 1;
  const double len = cumulative[i + 1] - cumulative[i];
  frac = len > 0 ? (s - cumulative[i]) / len : 0.0;
  return i;
}

}  // namespace

Vec3 pointAtArcLength(const Polyline& line, const std::vector<double>& cumulative, double s) {
  if (line.size() < 2) return line.front();
  double f = 0;
  const size_t i = segmentAt(cumulative, s, f);
  return line[i] + f * (line[i + 1] - line[i]);
}

Vec3 tangentAtArcLength(const Polyline& line, const std::vector<double>& cumulative, double s) {
  if (line.size() < 2) return {0, 0, 1};
  double f = 0;
  const size_t i = segmentAt(cumulative, s, f);
  const Vec3 here = normalized(line[i + 1] - line[i]);
  // Blend linearly with the neighbouring segment over the half segments either side of a vertex.
  if (f < 0.5 && i > 0) {
    const Vec3 before = normalized(line[i] - line[i - 1]);
    return normalized((0.5 + f) * here + (0.5 - f) * before);
  }
  if (f > 0.5 && i + 2 < line.size()) {
    const Vec3 after = normalized(line[i + 2] - line[i + 1]);
    return normalized((1.5 - f) * here + (f - 0.5) * after);
  }
  return here;
}

Polyline resample(const Polyline& line, double spacingMm) {
  if (line.size() < 2 || !(spacingMm > 0)) return line;
  const std::vector<double> cumulative = arcLengths(line);
  const double length = cumulative.back();
  Polyline out;
  const int n = static_cast<int>(std::floor(length / spacingMm + 1e-9));
  for (int k = 0; k <= n; ++k) out.push_back(pointAtArcLength(line, cumulative, k * spacingMm));
  if (length - n * spacingMm > 1e-6 * spacingMm) out.push_back(line.back());
  return out;
}

Polyline thin(const Polyline& line, double minSpacingMm) {
  if (line.size() < 2) return line;
  Polyline out{line.front()};
  for (size_t i = 1; i + 1 < line.size(); ++i)
    if (norm(line[i] - out.back()) >= minSpacingMm) out.push_back(line[i]);
  if (out.size() > 1 && norm(line.back() - out.back()) < minSpacingMm) out.pop_back();
  out.push_back(line.back());
  return out;
}

Polyline smooth(const Polyline& line, double sigmaMm) {
  if (line.size() < 3 || !(sigmaMm > 0)) return line;
  const std::vector<double> s = arcLengths(line);
  Polyline out(line.size());
  out.front() = line.front();
  out.back() = line.back();
  const double reach = 3 * sigmaMm;
  for (size_t i = 1; i + 1 < line.size(); ++i) {
    // A symmetric window (as far as the nearer end allows) keeps the ends from pulling
    // the points next to them inwards along the curve.
    const double half = std::min({reach, s[i] - s.front(), s.back() - s[i]});
    Vec3 sum;
    double weights = 0;
    for (size_t j = 0; j < line.size(); ++j) {
      const double d = s[j] - s[i];
      if (std::abs(d) > half + 1e-9) continue;
      const double w = std::exp(-0.5 * d * d / (sigmaMm * sigmaMm));
      sum = sum + w * line[j];
      weights += w;
    }
    out[i] = (1.0 / weights) * sum;
  }
  return out;
}

}  // namespace picking
