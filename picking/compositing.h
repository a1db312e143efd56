// Front-to-back compositing of corrected per-sample opacities.
#pragma once
#include <vector>

namespace picking {

// accumulated[k] = A after sample k: A_{k+1} = A_k + (1 - A_k) a'_k. The transmittance
// T = 1 - A is carried separately (A += T a', T *= 1 - a') so that A keeps its precision
// while small and T while A saturates: A stays monotone, in [0, 1], and never NaN.
// contribution (optional) receives T_k a'_k, the sample's share of the pixel's opacity.
// Returns the final accumulated opacity.
double composite(const std::vector<double>& opacity, std::vector<double>& accumulated,
                 std::vector<double>* contribution = nullptr);

}  // namespace picking
