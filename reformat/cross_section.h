// The cross-section perpendicular to a curve at one arc length, and the lumen's size in it.
#pragma once
#include "picking/polyline.h"
#include "picking/scene.h"
#include "reformat/image.h"

namespace reformat {

struct CrossSectionOptions {
  double widthMm = 40;   // square image side
  double pixelMm = 0.25;
  double rotationDeg = 0;  // as in CprOptions: the image's x axis is the rotated normal
  int directions = 360;    // radial boundary directions for the measurement
};

struct LumenMeasure {
  bool valid = false;  // false: the centre is outside the volume or a boundary is missing
  double levelValue = 0;       // the boundary level: halfway between centre and background
  double minDiameterMm = 0, maxDiameterMm = 0;  // over chords through the centre
  double areaMm2 = 0;          // of the boundary polygon
  picking::Vec3 centroidLps;   // of the boundary polygon
  double offCentreMm = 0;      // centroid to the curve point
};

struct CrossSection {
  Image image;  // x along the normal, y along the binormal, the curve point at the centre
  picking::Vec3 pointLps, tangent, normal, binormal;
  double arcLengthMm = 0;
  LumenMeasure lumen;
};

// At arc length sMm (clamped to the curve). The lumen is the region around the curve point
// brighter than halfway between the value there and the background (the median of the
// values on the image's inscribed circle): the half-maximum boundary, which lies on a
// tube's true wall whatever its contrast. Throws std::invalid_argument as curvedReformat.
CrossSection crossSection(const picking::VolumeView& volume, const picking::Polyline& curve, double sMm,
                          const CrossSectionOptions& options = {});

}  // namespace reformat
