#include "render/pick_camera.h"

#include <cmath>

#include <vtkCamera.h>
#include <vtkRenderWindow.h>

namespace render {
namespace {

constexpr double kPi = 3.14159265358979323846;

core::Vec3 vec(const double* v) { return {v[0], v[1], v[2]}; }

}  // namespace

picking::Camera cameraFrom(vtkRenderer* renderer) {
  vtkCamera* c = renderer->GetActiveCamera();
  picking::Camera cam;
  cam.positionLps = vec(c->GetPosition());
  cam.focalPointLps = vec(c->GetFocalPoint());
  cam.viewUp = vec(c->GetViewUp());
  cam.parallel = c->GetParallelProjection() != 0;
  cam.parallelScaleMm = c->GetParallelScale();
  cam.viewAngleDeg = c->GetViewAngle();
  if (c->GetUseHorizontalViewAngle()) {
    // picking::Camera's angle is vertical, as vtkCamera's default.
    const int* size = renderer->GetSize();
    const double aspect = size[1] > 0 ? double(size[0]) / size[1] : 1.0;
    cam.viewAngleDeg =
        2.0 * std::atan(std::tan(cam.viewAngleDeg * kPi / 360.0) / aspect) * 180.0 / kPi;
  }
  return cam;
}

picking::Ray rayThroughViewportPixel(vtkRenderer* renderer, int i, int j) {
  const int* size = renderer->GetSize();
  return picking::rayThroughPixel(cameraFrom(renderer), size[0], size[1], i + 0.5, j + 0.5);
}

bool rayForClick(vtkRenderer* renderer, double devicePixelRatio, double xLogical,
                 double yLogical, picking::Ray& ray) {
  const int* windowSize = renderer->GetRenderWindow()->GetSize();
  const int* origin = renderer->GetOrigin();  // bottom-left of the viewport, device px
  const int* size = renderer->GetSize();
  // Device pixel under the click, then relative to the viewport's top-left.
  const int xDevice = static_cast<int>(std::floor(xLogical * devicePixelRatio));
  const int yDevice = static_cast<int>(std::floor(yLogical * devicePixelRatio));
  const int i = xDevice - origin[0];
  const int j = yDevice - (windowSize[1] - origin[1] - size[1]);
  if (i < 0 || j < 0 || i >= size[0] || j >= size[1]) return false;
  ray = rayThroughViewportPixel(renderer, i, j);
  return true;
}

}  // namespace render
