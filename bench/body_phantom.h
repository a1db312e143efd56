// The benchmarks' CT-like body (bench_big_volume, bench_launch): air, a 60 HU body (an elliptic
// cylinder along the slices), a 700 HU spine rod and two contrast vessels winding along the
// series, so that a different structure lies under each pixel and the ray casters' space
// leaping sees what a CT gives it.
#pragma once
#include <cmath>

namespace bench {

// Hounsfield units at voxel (x, y, z) of a width x height slice.
inline double bodyHuAt(double x, double y, double z, double width, double height) {
  const double bx = (x - 0.5 * width) / (0.42 * width), by = (y - 0.5 * height) / (0.34 * height);
  double hu = -1000;
  if (bx * bx + by * by < 1) hu = 60;
  const double sx = (x - 0.5 * width) / (0.06 * width), sy = (y - 0.68 * height) / (0.06 * height);
  if (sx * sx + sy * sy < 1) hu = 700;
  for (double phase : {0.0, M_PI}) {
    const double vx = x - width * (0.5 + 0.22 * std::cos(z * 0.004 + phase));
    const double vy = y - height * (0.45 + 0.1 * std::sin(z * 0.004 + phase));
    if (vx * vx + vy * vy < std::pow(0.04 * width, 2)) hu = 300;
  }
  return hu;
}

}  // namespace bench
