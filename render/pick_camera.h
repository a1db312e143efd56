// The one camera + pixel-ray set-up shared by the GUI's pick and the consistency test.
//
// VTK renders in device pixels (Qt logical pixels x devicePixelRatio) with the origin at the
// bottom-left of the window; picking::rayThroughPixel takes device pixels from the top-left
// of the viewport and casts through the pixel centre. These functions do that conversion
// once, so that a click hits exactly the ray of the pixel it landed on.
#pragma once
#include <vtkRenderer.h>

#include "picking/ray.h"

namespace render {

// The renderer's active camera as picking's camera (LPS mm, since VTK world = LPS).
picking::Camera cameraFrom(vtkRenderer* renderer);

// Ray through the centre of device pixel (column i, row j), counted from the top-left of
// the renderer's viewport.
picking::Ray rayThroughViewportPixel(vtkRenderer* renderer, int i, int j);

// Ray for a click at (xLogical, yLogical) in Qt logical pixels relative to the widget's
// top-left; devicePixelRatio as QWidget::devicePixelRatioF(). Returns false when the click
// lies outside the renderer's viewport.
bool rayForClick(vtkRenderer* renderer, double devicePixelRatio, double xLogical,
                 double yLogical, picking::Ray& ray);

}  // namespace render
