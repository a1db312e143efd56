#include "markups/markups.h"

#include <cmath>

namespace markups {

double Line::lengthMm() const { return norm(pointsLps[1] - pointsLps[0]); }

double Angle::angleDeg() const {
  const core::Vec3 a = pointsLps[0] - pointsLps[1], b = pointsLps[2] - pointsLps[1];
  if (!(norm(a) > 0) || !(norm(b) > 0)) return 0;
  // atan2 of |a x b| and a . b stays accurate near 0 and 180 degrees, unlike acos.
  return std::atan2(norm(cross(a, b)), dot(a, b)) * 180.0 / M_PI;
}

}  // namespace markups
