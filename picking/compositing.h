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

// The CPU ray caster's compositing (vtkFixedPointVolumeRayCastMapper, 9.1): the remaining
// opacity starts at 0x7fff; each sample with a nonzero 15-bit table entry a multiplies it,
// rem = (rem * (0x7fff - a) + 0x7fff) >> 15, and the ray stops once rem < 0xff (A > ~0.992).
// What it accumulates and shows is the colour, each product rounded up ((x + 0x7fff) >> 15), so
// a white pixel ends up to ~2/255 brighter than 1 - rem: accumulated[k] is the colour a white
// TF has after sample k (held after the stop), in [0, 1], monotone; contribution as above.
double compositeFixedPoint(const std::vector<unsigned short>& opacity15, std::vector<double>& accumulated,
                           std::vector<double>* contribution = nullptr);

}  // namespace picking
