// The crop box's cut drawn over an MPR pane (render/crop_box_cut.h): the outline and a
// marker at each corner, in the crop colour (the 3D view's box outline has the same). As
// render/measure_overlay, its own renderer on a new top layer of the pane's window sharing
// the pane's camera and viewport, so it is never hidden by the slice. VTK only.
#pragma once
#include <vtkSmartPointer.h>

#include "render/crop_box_cut.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace render {

class CropBoxOverlay {
 public:
  explicit CropBoxOverlay(vtkRenderer* pane);
  ~CropBoxOverlay();
  CropBoxOverlay(const CropBoxOverlay&) = delete;
  CropBoxOverlay& operator=(const CropBoxOverlay&) = delete;

  // Replaces what is drawn (an empty cut: nothing); the caller renders the window.
  void show(const CropBoxCut& cut);
  bool shown() const;

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkActor> lines_, corners_;
};

}  // namespace render
