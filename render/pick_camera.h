// The one camera + pixel-ray set-up shared by the GUI's pick and the consistency test.
//
// VTK renders in device pixels (Qt logical pixels x devicePixelRatio) with the origin at the
// bottom-left of the window; picking::rayThroughPixel takes device pixels from the top-left
// of the viewport and casts through the pixel centre. These functions do that conversion
// once, so that a click hits exactly the ray of the pixel it landed on.
#pragma once
#include <vtkRenderer.h>

#include <array>

#include "picking/ray.h"

namespace render {

// The renderer's active camera as picking's camera (LPS mm, since VTK world = LPS).
picking::Camera cameraFrom(vtkRenderer* renderer);

// VTK's CPU ray caster draws its image (one ray per pixel of the part in use) as a texture whose
// first and last texel centres sit on the quad's edges, so viewport pixel m shows, linearly
// blended, the rays at m' + 0.5 - (m' + 0.5) / N (m' = m - the image's origin, N its width in
// use): up to half a pixel inwards. This maps a pixel-centre position (viewport px from the
// top-left) to where the ray it shows is cast; unchanged when no CPU ray caster draws.
std::array<double, 2> cpuDisplayedPixel(vtkRenderer* renderer, double xPx, double yPx);

// Ray through the centre of device pixel (column i, row j), counted from the top-left of
// the renderer's viewport: the ray the pixel shows (cpuDisplayedPixel for the CPU ray caster).
picking::Ray rayThroughViewportPixel(vtkRenderer* renderer, int i, int j);

// Ray for a click at (xLogical, yLogical) in Qt logical pixels relative to the widget's
// top-left; devicePixelRatio as QWidget::devicePixelRatioF(). Returns false when the click
// lies outside the renderer's viewport.
bool rayForClick(vtkRenderer* renderer, double devicePixelRatio, double xLogical,
                 double yLogical, picking::Ray& ray);

}  // namespace render
