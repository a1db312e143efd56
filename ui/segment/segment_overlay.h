// How segments are drawn (docs/segment.md, "In the workstation"): in an MPR pane, the cut of
// each segment through the pane's slice as a translucent fill of its colour (nearest voxel
// at every pixel of the pane's resliced image, so what is drawn is what the mask holds),
// on its own layer above the image; in the 3D view, each segment's closed surface
// (segment::labelSurface) as an opaque actor of its colour inside the volume rendering.
#pragma once
#include <vtkSmartPointer.h>

#include <vector>

#include "segment/mesh.h"
#include "ui/segment/segment_state.h"

class vtkActor;
class vtkImageActor;
class vtkImageData;
class vtkPolyData;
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

// A segment's surface as VTK polydata (LPS mm) and an actor of its colour.
vtkSmartPointer<vtkPolyData> meshPolyData(const segment::Mesh& mesh);
vtkSmartPointer<vtkActor> segmentSurfaceActor(vtkPolyData* surface, const std::array<uint8_t, 3>& colour);

}  // namespace ui
