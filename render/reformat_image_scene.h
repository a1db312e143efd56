// A reformatted image (a CPR or a cross-section, reformat::Image) shown in its own render
// window: the image with window/level in values (HU for CT), pixel x to the right and row 0
// at the top (a CPR's length runs down), fitted to the viewport, plus a marker row across
// it (the cross-section's place on the CPR) and a dashed middle column (the curve). VTK only.
#pragma once
#include <vtkSmartPointer.h>

#include "reformat/image.h"
#include "render/window_level.h"

class vtkActor;
class vtkImageActor;
class vtkImageData;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;

namespace render {

class ReformatImageScene {
 public:
  ReformatImageScene();
  ~ReformatImageScene();
  ReformatImageScene(const ReformatImageScene&) = delete;
  ReformatImageScene& operator=(const ReformatImageScene&) = delete;

  void attach(vtkRenderWindow* window);
  // Copies the values; NaN (outside the volume) shows black.
  void setImage(const reformat::Image& image);
  void clear();
  bool hasImage() const { return hasImage_; }
  void setWindowLevel(const WindowLevel& windowLevel);
  // Marker across the image at a row position in mm from the top; negative hides it.
  void setMarkerRowMm(double yMm);
  void setMiddleColumnShown(bool shown);
  void fit();  // the whole image in the viewport
  // Display point (device px, origin bottom-left) -> image mm (x right, y down from row 0).
  void displayToImageMm(double xPx, double yPx, double out[3]) const;
  vtkRenderer* renderer() const;
  vtkImageData* imageData() const;  // x right, row 0 at y = 0 (drawn at the top)

 private:
  void updateLines();

  bool hasImage_ = false;
  reformat::Image image_;  // geometry only (values are in data_)
  double markerYMm_ = -1;
  bool middleColumn_ = false;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkImageData> data_;
  vtkSmartPointer<vtkImageActor> actor_;
  vtkSmartPointer<vtkPolyData> lines_;
  vtkSmartPointer<vtkActor> linesActor_;
};

}  // namespace render
