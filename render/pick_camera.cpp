#include "render/pick_camera.h"

#include <cmath>

#include <vtkCamera.h>
#include <vtkFixedPointRayCastImage.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkRenderWindow.h>
#include <vtkVolume.h>
#include <vtkVolumeCollection.h>

namespace render {
namespace {

constexpr double kPi = 3.14159265358979323846;

core::Vec3 vec(const double* v) { return {v[0], v[1], v[2]}; }

// The CPU ray caster of a visible volume in the renderer, if one draws.
vtkFixedPointVolumeRayCastMapper* cpuMapperOf(vtkRenderer* renderer) {
  vtkVolumeCollection* volumes = renderer->GetVolumes();
  vtkCollectionSimpleIterator it;
  volumes->InitTraversal(it);
  while (vtkVolume* v = volumes->GetNextVolume(it))
    if (v->GetVisibility())
      if (auto* m = vtkFixedPointVolumeRayCastMapper::SafeDownCast(v->GetMapper())) return m;
  return nullptr;
}

// One axis of cpuDisplayedPixel: pixel-centre coordinate x (viewport px) -> the position of
// the ray that shows there, in the same units.
double displayedAlong(double x, double pxPerImagePx, int origin, int inUse) {
  if (inUse < 2 || !(pxPerImagePx > 0)) return x;
  const double f = (x / pxPerImagePx - origin) / inUse;  // across the textured quad
  if (f < 0 || f > 1) return x;
  return pxPerImagePx * (origin + f * (inUse - 1) + 0.5);
}

}  // namespace

std::array<double, 2> cpuDisplayedPixel(vtkRenderer* renderer, double xPx, double yPx) {
  vtkFixedPointVolumeRayCastMapper* mapper = cpuMapperOf(renderer);
  if (mapper == nullptr || mapper->GetRayCastImage() == nullptr) return {xPx, yPx};
  vtkFixedPointRayCastImage* image = mapper->GetRayCastImage();
  const int* size = renderer->GetSize();
  const int* viewport = image->GetImageViewportSize();
  const int* origin = image->GetImageOrigin();
  const int* inUse = image->GetImageInUseSize();
  if (viewport[0] < 1 || viewport[1] < 1) return {xPx, yPx};
  const double sx = double(size[0]) / viewport[0], sy = double(size[1]) / viewport[1];
  const double x = displayedAlong(xPx, sx, origin[0], inUse[0]);
  // The image's rows run bottom-up, the viewport's pixels top-down.
  const double y = size[1] - displayedAlong(size[1] - yPx, sy, origin[1], inUse[1]);
  return {x, y};
}

picking::Camera cameraFrom(vtkRenderer* renderer) {
  vtkCamera* c = renderer->GetActiveCamera();
  picking::Camera cam;
  cam.positionLps = vec(c->GetPosition());
  cam.focalPointLps = vec(c->GetFocalPoint());
  cam.viewUp = vec(c->GetViewUp());
  cam.parallel = c->GetParallelProjection() != 0;
  cam.parallelScaleMm = c->GetParallelScale();
  cam.viewAngleDeg = c->GetViewAngle();
  cam.nearMm = c->GetClippingRange()[0];  // where the CPU ray caster's sample grid starts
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
  const std::array<double, 2> shown = cpuDisplayedPixel(renderer, i + 0.5, j + 0.5);
  return picking::rayThroughPixel(cameraFrom(renderer), size[0], size[1], shown[0], shown[1]);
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
