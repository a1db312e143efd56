// A renderer drawn over a pane's renderer in a layer of its own, above everything already
// there: the same camera and viewport, no interaction. The MPR panes' overlays (measurements,
// the crop box's cut, segments) stack this way, so each draws over the image and the others.
#pragma once
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace render {

inline void stackOverPane(vtkRenderer* overlay, vtkRenderer* pane) {
  overlay->InteractiveOff();
  overlay->SetActiveCamera(pane->GetActiveCamera());
  overlay->SetViewport(pane->GetViewport());
  if (vtkRenderWindow* window = pane->GetRenderWindow()) {
    const int layer = window->GetNumberOfLayers();
    window->SetNumberOfLayers(layer + 1);
    overlay->SetLayer(layer);
    window->AddRenderer(overlay);
  }
}

inline void unstackFromPane(vtkRenderer* overlay) {
  if (vtkRenderWindow* window = overlay->GetRenderWindow()) window->RemoveRenderer(overlay);
}

}  // namespace render
