// The view-aligned slice in the 3D view: an oblique reslice of the volume through a point,
// perpendicular to a normal (the viewing direction at the time of the pick). It shares the
// volume's model->LPS matrix, so it lies exactly where the DVR draws the anatomy.
#pragma once
#include <vtkImageResliceMapper.h>
#include <vtkImageSlice.h>
#include <vtkPlane.h>
#include <vtkSmartPointer.h>

#include "core/vec3.h"
#include "render/vtk_volume.h"
#include "render/window_level.h"

namespace render {

class ViewSlice {
 public:
  ViewSlice();
  vtkImageSlice* prop() const { return slice_; }

  void setVolume(const render::VtkVolume& data);  // hides the slice
  void setPlane(const core::Vec3& pointLps, const core::Vec3& normalLps);
  void moveAlongNormal(double distanceMm);
  core::Vec3 pointLps() const { return pointLps_; }
  core::Vec3 normalLps() const { return normalLps_; }  // unit length

  void setShown(bool shown);
  bool shown() const;
  void setWindowLevel(double window, double level);

 private:
  vtkSmartPointer<vtkImageSlice> slice_;
  vtkSmartPointer<vtkImageResliceMapper> mapper_;
  vtkSmartPointer<vtkPlane> plane_;
  core::Vec3 pointLps_, normalLps_{0, 0, 1};
  WindowLevel windowLevel_;   // in values
  picking::Rescale rescale_;  // the shown volume's voxels -> values
};

}  // namespace render
