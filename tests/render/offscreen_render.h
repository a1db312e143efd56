// Renders one DVR frame offscreen with the workstation's own pipeline (render::makeDvr) and
// reads the pixels back, so the test sees exactly what the GUI would draw.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "picking/ray.h"
#include "picking/scene.h"
#include "render/vtk_volume.h"

namespace consistency {

struct Frame {
  int widthPx = 0, heightPx = 0;
  std::vector<unsigned char> grey;  // red channel, row 0 = top (Qt convention)
  core::Vec3 farPlanePointLps, viewDirection;  // the camera's far clipping plane
  // What the mapper was given (model-space cropping planes, LPS clip planes).
  std::optional<std::array<double, 6>> croppingPlanesModel;
  std::vector<picking::ClipPlane> clipPlanesLps;
  int at(int i, int j) const { return grey[static_cast<size_t>(j) * widthPx + i]; }
};

class OffscreenView {
 public:
  OffscreenView(int widthPx, int heightPx);
  // Black background, the scene's DVR, the given camera; returns the image.
  Frame render(const render::VtkVolume& data, const picking::Scene& scene,
               const picking::Camera& camera);
  vtkRenderer* renderer() const { return renderer_; }

 private:
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  std::shared_ptr<void> dvr_;  // the last frame's pipeline (render::DvrPipeline)
};

}  // namespace consistency
