#include "picking/wysiwyp_intervals.h"

#include <algorithm>
#include <cmath>

namespace picking {

double OpacityCurve::at(double s) const {
  const double u = (s - firstS) / stepMm;
  const int last = static_cast<int>(A.size()) - 1;
  if (!(u > 0)) return A.front();
  if (u >= last) return A.back();
  const int j = static_cast<int>(u);
  return A[j] + (u - j) * (A[j + 1] - A[j]);
}

void buildCurve(const std::vector<double>& accumulated, double firstSampleS, double stepMm, int scaleSteps,
                OpacityCurve& curve) {
  const int n = static_cast<int>(accumulated.size());
  curve.firstS = firstSampleS - 0.5 * stepMm;
  curve.stepMm = stepMm;
  curve.A.resize(n + 2);
  curve.A[0] = 0.0;
  std::copy(accumulated.begin(), accumulated.end(), curve.A.begin() + 1);
  curve.A[n + 1] = n > 0 ? accumulated[n - 1] : 0.0;
  const int m = n + 2;
  const int k = std::max(1, scaleSteps);
  curve.scaleSteps = k;
  // Outside the curve A is 0 before the entry and constant after the exit.
  auto value = [&](int j) { return j < 0 ? 0.0 : curve.A[std::min(j, m - 1)]; };
  const double width = k * stepMm;
  curve.dA.resize(m);
  curve.ddA.resize(m);
  for (int j = 0; j < m; ++j) {
    const double before = value(j - k), here = curve.A[j], after = value(j + k);
    curve.dA[j] = (after - before) / (2 * width);
    curve.ddA[j] = (after - 2 * here + before) / (width * width);
  }
}

namespace {

int signOf(double v, double band) { return v > band ? 1 : (v < -band ? -1 : 0); }

// Where A'' crosses zero between points j-1 and j of opposite strict signs.
double zeroCrossing(const OpacityCurve& c, int j) {
  const double a = c.ddA[j - 1], b = c.ddA[j];
  return c.sOf(j - 1) + a / (a - b) * c.stepMm;
}

}  // namespace

IntervalSearch findIntervals(const OpacityCurve& curve, double zeroBandRelative) {
  IntervalSearch out;
  double maxAbs = 0;
  for (double v : curve.ddA) maxAbs = std::max(maxAbs, std::abs(v));
  if (!(maxAbs > 0)) return out;
  const double band = zeroBandRelative * maxAbs;
  const int m = static_cast<int>(curve.ddA.size());
  bool open = false;
  double s0 = 0;
  auto close = [&](double s1) {
    if (!open) return;
    if (s1 < s0) s0 = s1 = 0.5 * (s0 + s1);  // a rise narrower than the stencil
    out.intervals.push_back({s0, s1, curve.at(s1) - curve.at(s0)});
    open = false;
  };
  // A stencil of +-k points sees a bend k-1 points early (onset) or late (end); bounds
  // taken at the zero band are moved back by that much, exact for a sharp bend.
  const double bandShift = (curve.scaleSteps - 1) * curve.stepMm;
  int prev = 0;  // A'' is 0 before the curve (A == 0 there)
  for (int j = 0; j < m; ++j) {
    const int sign = signOf(curve.ddA[j], band);
    if (prev < 0 && sign >= 0) {
      // From a zero band (a plateau) the bound sits on the last bending point, the
      // negative one; across a strict sign change, at the interpolated zero crossing.
      close(sign > 0 ? zeroCrossing(curve, j) : curve.sOf(j - 1) - bandShift);
    }
    if (prev <= 0 && sign > 0) {
      const double lower = (prev < 0 && j > 0) ? zeroCrossing(curve, j) : curve.sOf(j) + bandShift;
      // Still open here means A'' went from positive into the zero band without turning
      // negative: A rose at a constant rate (fog) until this new rise. That stretch ends
      // where the new one begins, or fog would swallow every structure behind it.
      close(lower);
      s0 = lower;
      open = true;
    }
    prev = sign;
  }
  close(curve.sOf(m - 1));
  for (int i = 0; i < static_cast<int>(out.intervals.size()); ++i) {
    const double jump = out.intervals[i].jump;
    if (out.best < 0 || jump > out.intervals[out.best].jump * (1 + 1e-9)) {
      out.runnerUp = out.best;
      out.best = i;
    } else if (out.runnerUp < 0 || jump > out.intervals[out.runnerUp].jump * (1 + 1e-9)) {
      out.runnerUp = i;
    }
  }
  return out;
}

}  // namespace picking
