// The view-aligned slice in the 3D view: an oblique reslice of the volume through a point,
// perpendicular to a normal (the viewing direction at the time of the pick). It shares the
// volume's model->LPS matrix, so it lies exactly where the DVR draws the anatomy. Its
// render::SlicePlane is the one geometry of the picked plane: the picked-plane pane reads it
// from here (ui/views/picked_plane.h) instead of computing its own. What the window draws
// black (at or below its bottom: the air and padding around the patient) is transparent, so
// the slice hides only the anatomy's cut and the volume behind shows through the rest.
#pragma once
#include <vtkImageResliceMapper.h>
#include <vtkImageSlice.h>
#include <vtkLookupTable.h>
#include <vtkPlane.h>
#include <vtkSmartPointer.h>

#include "core/vec3.h"
#include "render/plane_reslice.h"
#include "render/slice_plane.h"
#include "render/vtk_volume.h"
#include "render/window_level.h"

namespace render {

class ViewSlice {
 public:
  ViewSlice();
  vtkImageSlice* prop() const { return slice_; }

  void setVolume(const render::VtkVolume& data);  // hides the slice
  void setPlane(const SlicePlane& plane);
  // Through the point, perpendicular to the normal, with the default up (render::defaultUp).
  void setPlane(const core::Vec3& pointLps, const core::Vec3& normalLps);
  void moveTo(const core::Vec3& pointLps);  // keeps the orientation
  void moveAlongNormal(double distanceMm);
  const SlicePlane& plane() const { return plane_; }
  core::Vec3 pointLps() const { return plane_.centreLps; }
  core::Vec3 normalLps() const { return plane_.normalLps; }  // unit length

  // Thick like the picked pane (render/plane_reslice.h's Slab, centred on the plane): the
  // mapper composites it, so the 3D view shows the slab the pane reads. Thin by default.
  void setSlab(const Slab& slab);
  const Slab& slab() const { return slab_; }

  void setShown(bool shown);
  bool shown() const;
  void setWindowLevel(double window, double level);

 private:
  vtkSmartPointer<vtkImageSlice> slice_;
  vtkSmartPointer<vtkImageResliceMapper> mapper_;
  vtkSmartPointer<vtkPlane> vtkPlane_;
  vtkSmartPointer<vtkLookupTable> greys_;  // the window's grey ramp; below it transparent
  SlicePlane plane_;
  Slab slab_;
  WindowLevel windowLevel_;   // in values
  picking::Rescale rescale_;  // the shown volume's voxels -> values
};

}  // namespace render
