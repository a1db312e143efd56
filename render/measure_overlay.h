// Rulers and angles drawn over a pane (render/measure_geometry.h says what): lines, point
// markers of a fixed size on screen (the point being dragged larger, in magenta) and a text
// label with the value, in LPS mm. The overlay
// is its own renderer on a new top layer of the pane's window that shares the pane's camera
// and viewport, so measurements stay visible in front of the volume rendering and of the
// MPR slice and never fight them for depth. VTK only.
#pragma once
#include <vector>

#include <vtkSmartPointer.h>

#include "render/measure_geometry.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace render {

class MeasureOverlay {
 public:
  // pane: the renderer whose camera and window the overlay follows (a pane's renderer()).
  explicit MeasureOverlay(vtkRenderer* pane);
  ~MeasureOverlay();
  MeasureOverlay(const MeasureOverlay&) = delete;
  MeasureOverlay& operator=(const MeasureOverlay&) = delete;

  // Replaces what is drawn; the caller renders the window.
  void show(const std::vector<MeasureGeometry>& measures);
  vtkRenderer* renderer() const;

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkPolyData> lines_, selectedLines_, points_, grabbed_;
  vtkSmartPointer<vtkActor> lineActor_, selectedActor_, pointActor_, grabbedActor_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
};

}  // namespace render
