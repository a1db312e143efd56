// WYSIWYP's core: the accumulated-opacity curve A(s), its derivatives, and the intervals
// between the zero crossings of A'' (docs/picking.md, "Intervals").
#pragma once
#include <vector>

#include "picking/pick.h"

namespace picking {

// A(s) as a curve: point 0 is A = 0 half a step before the first sample, point j >= 1 is
// A after sample j-1, placed half a step after it (each sample stands for the step centred
// on it), and one trailing point repeats the last value so a rise that runs up to the
// exit still ends. Points are uniformly spaced by stepMm from firstS.
struct OpacityCurve {
  double firstS = 0, stepMm = 1;
  int scaleSteps = 1;  // the derivative stencil's half width in points
  std::vector<double> A, dA, ddA;
  double at(double s) const;  // linear interpolation, clamped to the curve's ends
  double sOf(int j) const { return firstS + j * stepMm; }
};

// Builds the curve from A after each sample (see compositing.h); derivatives by central
// differences over +-scaleSteps points (the derivative scale: scaleSteps * stepMm).
void buildCurve(const std::vector<double>& accumulated, double firstSampleS, double stepMm, int scaleSteps,
                OpacityCurve& curve);

struct IntervalSearch {
  std::vector<Interval> intervals;  // front to back
  int best = -1, runnerUp = -1;     // indices into intervals
};

// Lower bounds where A'' becomes positive after <= 0, upper bounds where it becomes >= 0
// after < 0; |A''| <= zeroBandRelative * max|A''| counts as zero. Each lower bound pairs
// with the first upper bound after it (by position); a straight negative -> positive
// change ends one interval and begins the next at the same sub-sample point, and so does a
// lower bound reached while an interval is still open (A'' positive, then zero, then
// positive again: a constant-rate rise such as fog, then a new structure). best is the
// largest jump, the front-most among equal jumps (relative tolerance 1e-9).
IntervalSearch findIntervals(const OpacityCurve& curve, double zeroBandRelative);

}  // namespace picking
