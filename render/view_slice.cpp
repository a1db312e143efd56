#include "render/view_slice.h"

#include <vtkImageProperty.h>

namespace render {

ViewSlice::ViewSlice()
    : slice_(vtkSmartPointer<vtkImageSlice>::New()),
      mapper_(vtkSmartPointer<vtkImageResliceMapper>::New()),
      plane_(vtkSmartPointer<vtkPlane>::New()) {
  // The slice plane is given in world (LPS) coordinates; the mapper maps it through the
  // prop's user matrix into the image.
  mapper_->SetSlicePlane(plane_);
  mapper_->SliceFacesCameraOff();
  mapper_->SliceAtFocalPointOff();
  mapper_->AutoAdjustImageQualityOff();  // keep linear interpolation while rotating
  slice_->SetMapper(mapper_);
  slice_->GetProperty()->SetInterpolationTypeToLinear();
  setWindowLevel(windowLevel_.window, windowLevel_.level);
  slice_->VisibilityOff();
}

void ViewSlice::setVolume(const VtkVolume& data) {
  rescale_ = {data.volume->rescale.slope, data.volume->rescale.intercept};
  setWindowLevel(windowLevel_.window, windowLevel_.level);
  mapper_->SetInputData(data.image);
  slice_->SetUserMatrix(data.modelToLps);
  slice_->VisibilityOff();
}

void ViewSlice::setPlane(const core::Vec3& pointLps, const core::Vec3& normalLps) {
  pointLps_ = pointLps;
  normalLps_ = core::normalized(normalLps);
  plane_->SetOrigin(pointLps_.x, pointLps_.y, pointLps_.z);
  plane_->SetNormal(normalLps_.x, normalLps_.y, normalLps_.z);
}

void ViewSlice::moveAlongNormal(double distanceMm) {
  setPlane(pointLps_ + distanceMm * normalLps_, normalLps_);
}

void ViewSlice::setShown(bool shown) { slice_->SetVisibility(shown ? 1 : 0); }

bool ViewSlice::shown() const { return slice_->GetVisibility() != 0; }

void ViewSlice::setWindowLevel(double window, double level) {
  windowLevel_ = {window, level};
  const WindowLevel voxels = inVoxelUnits(windowLevel_, rescale_);
  slice_->GetProperty()->SetColorWindow(voxels.window);
  slice_->GetProperty()->SetColorLevel(voxels.level);
}

}  // namespace render
