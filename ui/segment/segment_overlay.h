// How segments are drawn (docs/segment.md, "In the workstation"): in an MPR pane, the cut of
// each segment through the pane's slice as a translucent fill of its colour (nearest voxel
// at every pixel of the pane's resliced image, so what is drawn is what the mask holds),
// on its own layer above the image. (In the 3D view a segment is a surface of the scene:
// SegmentTool::sceneSurfaces.)
#pragma once
#include <vtkSmartPointer.h>

#include <vector>

#include "ui/segment/segment_state.h"

class vtkImageActor;
class vtkImageData;
class vtkRenderer;

namespace ui {

class MprView;

class SegmentSliceOverlay {
 public:
  explicit SegmentSliceOverlay(MprView* pane);
  ~SegmentSliceOverlay();
  SegmentSliceOverlay(const SegmentSliceOverlay&) = delete;
  SegmentSliceOverlay& operator=(const SegmentSliceOverlay&) = delete;

  // The segments to draw on the pane's current slice (none: hidden). No render.
  void show(const std::vector<const Segment*>& segments, int selectedId);
  // Pixels of the last fill that show a segment (for tests): count of non-transparent pixels.
  int64_t filledPixels() const { return filled_; }

 private:
  MprView* pane_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkImageData> image_;
  vtkSmartPointer<vtkImageActor> actor_;
  int64_t filled_ = 0;
};

}  // namespace ui
