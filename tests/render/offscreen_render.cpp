#include "tests/render/offscreen_render.h"

#include <vtkCamera.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkUnsignedCharArray.h>

#include "render/dvr_config.h"

namespace consistency {

OffscreenView::OffscreenView(int widthPx, int heightPx)
    : window_(vtkSmartPointer<vtkRenderWindow>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()) {
  window_->SetOffScreenRendering(1);
  window_->SetMultiSamples(0);  // one ray per pixel centre, nothing blended across pixels
  window_->SetSize(widthPx, heightPx);
  window_->AddRenderer(renderer_);
  renderer_->SetBackground(0, 0, 0);
}

Frame OffscreenView::render(const render::VtkVolume& data, const picking::Scene& scene,
                            const picking::Camera& camera) {
  renderer_->RemoveAllViewProps();
  render::DvrPipeline dvr = render::makeDvr(data, scene, render::max3dTextureSize(window_));
  renderer_->AddVolume(dvr.volume);
  vtkCamera* c = renderer_->GetActiveCamera();
  c->SetPosition(camera.positionLps.x, camera.positionLps.y, camera.positionLps.z);
  c->SetFocalPoint(camera.focalPointLps.x, camera.focalPointLps.y, camera.focalPointLps.z);
  c->SetViewUp(camera.viewUp.x, camera.viewUp.y, camera.viewUp.z);
  c->SetViewAngle(camera.viewAngleDeg);
  c->SetParallelProjection(camera.parallel);
  c->SetParallelScale(camera.parallelScaleMm);
  renderer_->ResetCameraClippingRange();
  window_->Render();

  Frame f;
  const int* size = window_->GetSize();
  f.widthPx = size[0];
  f.heightPx = size[1];
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window_->GetPixelData(0, 0, f.widthPx - 1, f.heightPx - 1, 1, rgb);
  f.grey.resize(static_cast<size_t>(f.widthPx) * f.heightPx);
  for (int y = 0; y < f.heightPx; ++y)  // VTK rows run bottom-up
    for (int x = 0; x < f.widthPx; ++x)
      f.grey[static_cast<size_t>(f.heightPx - 1 - y) * f.widthPx + x] =
          rgb->GetValue(3 * (static_cast<vtkIdType>(y) * f.widthPx + x));
  const double* dop = c->GetDirectionOfProjection();
  f.viewDirection = {dop[0], dop[1], dop[2]};
  f.farPlanePointLps = camera.positionLps + c->GetClippingRange()[1] * f.viewDirection;
  if (dvr.active()->GetCropping()) {
    std::array<double, 6> planes{};
    dvr.active()->GetCroppingRegionPlanes(planes.data());
    f.croppingPlanesModel = planes;
  }
  if (vtkPlaneCollection* planes = dvr.active()->GetClippingPlanes()) {
    for (int n = 0; n < planes->GetNumberOfItems(); ++n) {
      vtkPlane* p = planes->GetItem(n);
      f.clipPlanesLps.push_back({{p->GetOrigin()[0], p->GetOrigin()[1], p->GetOrigin()[2]},
                                 {p->GetNormal()[0], p->GetNormal()[1], p->GetNormal()[2]}});
    }
  }
  // The volume stays until the next render: the CPU ray caster's rays are found through it
  // (render::cpuDisplayedPixel).
  dvr_ = std::make_shared<render::DvrPipeline>(std::move(dvr));
  return f;
}

}  // namespace consistency
