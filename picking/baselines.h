// The classic picking rules WYSIWYP is compared against (picking-spec.md, "Baselines").
// Each returns the index of the chosen sample, or -1 when the rule never fires.
#pragma once
#include <vector>

namespace picking {

int firstHitSample(const std::vector<double>& opacity);  // first opacity > 0
// First sample whose value exceeds the limit (threshold: accumulated A; isovalue: the
// sample's own, uncorrected opacity, given here as the corrected one and its limit corrected).
int firstSampleAbove(const std::vector<double>& values, double limit);
int maxValueSample(const std::vector<double>& value);  // NaN (non-finite data) skipped
int maxContributionSample(const std::vector<double>& contribution);  // -1 if all are 0

}  // namespace picking
