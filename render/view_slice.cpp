#include "render/view_slice.h"

#include <vtkImageProperty.h>

namespace render {

ViewSlice::ViewSlice()
    : slice_(vtkSmartPointer<vtkImageSlice>::New()),
      mapper_(vtkSmartPointer<vtkImageResliceMapper>::New()),
      vtkPlane_(vtkSmartPointer<vtkPlane>::New()),
      greys_(vtkSmartPointer<vtkLookupTable>::New()) {
  // The slice plane is given in world (LPS) coordinates; the mapper maps it through the
  // prop's user matrix into the image.
  mapper_->SetSlicePlane(vtkPlane_);
  mapper_->SliceFacesCameraOff();
  mapper_->SliceAtFocalPointOff();
  mapper_->AutoAdjustImageQualityOff();  // keep linear interpolation while rotating
  slice_->SetMapper(mapper_);
  slice_->GetProperty()->SetInterpolationTypeToLinear();
  // A grey ramp over the window (the property's window/level set the table's range), values
  // below it transparent: the slice is drawn in the opaque pass, whose polygon shader discards
  // fragments of alpha 0, so no colour and no depth are written there and the ray caster
  // (GPU or CPU) goes on behind the slice.
  greys_->SetNumberOfTableValues(256);
  greys_->SetHueRange(0, 0);
  greys_->SetSaturationRange(0, 0);
  greys_->SetValueRange(0, 1);
  greys_->SetAlphaRange(1, 1);
  greys_->SetRampToLinear();
  greys_->Build();
  greys_->SetBelowRangeColor(0, 0, 0, 0);
  greys_->UseBelowRangeColorOn();
  slice_->GetProperty()->SetLookupTable(greys_);
  slice_->GetProperty()->UseLookupTableScalarRangeOff();
  setWindowLevel(windowLevel_.window, windowLevel_.level);
  slice_->VisibilityOff();
}

void ViewSlice::setVolume(const VtkVolume& data) {
  rescale_ = {data.volume->rescale.slope, data.volume->rescale.intercept};
  setWindowLevel(windowLevel_.window, windowLevel_.level);
  setSlab(slab_);  // the min/max swap follows the new rescale
  mapper_->SetInputData(data.image);
  slice_->SetUserMatrix(data.modelToLps);
  slice_->VisibilityOff();
}

void ViewSlice::setPlane(const SlicePlane& plane) {
  plane_ = plane;
  const core::Vec3 &p = plane_.centreLps, &n = plane_.normalLps;
  vtkPlane_->SetOrigin(p.x, p.y, p.z);
  vtkPlane_->SetNormal(n.x, n.y, n.z);
}

void ViewSlice::setPlane(const core::Vec3& pointLps, const core::Vec3& normalLps) {
  setPlane(makeSlicePlane(pointLps, normalLps, std::nullopt, plane_.width, plane_.height, plane_.pixelMm));
}

void ViewSlice::moveTo(const core::Vec3& pointLps) {
  SlicePlane p = plane_;
  p.centreLps = pointLps;
  setPlane(p);
}

void ViewSlice::moveAlongNormal(double distanceMm) { setPlane(movedAlongNormal(plane_, distanceMm)); }

void ViewSlice::setSlab(const Slab& slab) {
  slab_ = slab;
  mapper_->SetSlabThickness(slab.thicknessMm > 0 ? slab.thicknessMm : 0.0);
  // The mapper composites stored voxels: with a negative slope their maximum is the values'
  // minimum (as configureSlab swaps for the panes).
  const bool max = (slab.mode == SlabMode::Mip) != (rescale_.slope < 0);
  if (slab.mode == SlabMode::Mean) mapper_->SetSlabTypeToMean();
  else if (max) mapper_->SetSlabTypeToMax();
  else mapper_->SetSlabTypeToMin();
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
