// Curved planar reformation (Kanitsar et al., IEEE Vis 2002) along a curve in LPS mm.
// The first image axis runs across the curve, the second along it (row k at arc length
// k * pixelMm from the curve's start), the curve through the middle column.
#pragma once
#include <string>

#include "picking/polyline.h"
#include "picking/scene.h"
#include "reformat/image.h"

namespace reformat {

enum class CprMode {
  Straightened,  // each row along the curve's rotation-minimizing normal: the vessel straight
  Stretched,     // each row along one fixed direction: the curve's shape keeps its bends
};
const char* cprModeName(CprMode mode);                         // "straightened", "stretched"
bool cprModeFromName(const std::string& name, CprMode& mode);  // false for an unknown name

struct CprOptions {
  double widthMm = 40;    // across the curve
  double pixelMm = 0.5;   // square pixels
  CprMode mode = CprMode::Straightened;
  double rotationDeg = 0; // about the curve (straightened) or its chord (stretched)
};

// Throws std::invalid_argument for a curve of fewer than two distinct points or with
// non-finite coordinates, non-positive or non-finite width/pixel, a non-finite rotation, or
// an image over 64 M pixels.
Image curvedReformat(const picking::VolumeView& volume, const picking::Polyline& curve, const CprOptions& options);

}  // namespace reformat
