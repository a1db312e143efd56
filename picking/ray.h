// Rays in patient space, and the camera model the GUI's pick shares with the tests.
#pragma once
#include "core/vec3.h"

namespace picking {

// picking reads as geometry code: core's vector types under their short names.
using core::inverse;
using core::kIdentity3;
using core::Mat3;
using core::mul;
using core::Vec3;

struct Ray {
  Vec3 originLps;
  Vec3 direction;  // need not be unit length; the picker normalises it
  // Where the renderer's ray starts, in mm along the normalised direction from originLps:
  // the near clipping plane (0 when unknown). The CPU ray caster anchors its sample grid
  // there; the GPU one starts at the volume's (or a clip plane's) entry instead.
  double gridAnchorS = 0;
};

// Mirrors vtkCamera: position, focal point, view up, view angle (vertical, degrees)
// or parallel scale (half the viewport height in mm).
struct Camera {
  Vec3 positionLps;
  Vec3 focalPointLps;
  Vec3 viewUp{0, 0, 1};
  double viewAngleDeg = 30.0;
  bool parallel = false;
  double parallelScaleMm = 100.0;
  double nearMm = 0.0;  // the near clipping distance (vtkCamera::GetClippingRange()[0])
};

// The ray through a pixel centre. Pixel coordinates are device pixels with the origin
// at the top-left of the viewport (Qt convention); the centre of pixel (i, j) is
// (i + 0.5, j + 0.5). widthPx/heightPx are the viewport's size in device pixels.
Ray rayThroughPixel(const Camera& camera, int widthPx, int heightPx, double xPx, double yPx);

}  // namespace picking
