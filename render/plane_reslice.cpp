#include "render/plane_reslice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageReslice.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>

namespace render {

int slabSampleCount(double thicknessMm, double stepMm) {
  if (!(thicknessMm > 0)) return 1;
  return static_cast<int>(std::ceil(thicknessMm / stepMm - 1e-9)) + 1;
}

void configureSlab(vtkImageReslice* reslice, const Slab& slab, double smallestSpacingMm, bool negativeSlope) {
  const int samples = slabSampleCount(slab.thicknessMm, 0.5 * smallestSpacingMm);
  const double stepMm = samples > 1 ? slab.thicknessMm / (samples - 1) : 1.0;
  const double* spacing = reslice->GetOutputSpacing();
  reslice->SetOutputSpacing(spacing[0], spacing[1], stepMm);
  reslice->SetSlabNumberOfSlices(samples);
  reslice->SetSlabTrapezoidIntegration(1);
  reslice->SetSlabSliceSpacingFraction(1.0);
  const bool max = (slab.mode == SlabMode::Mip) != negativeSlope;
  if (slab.mode == SlabMode::Mean) reslice->SetSlabModeToMean();
  else if (max) reslice->SetSlabModeToMax();
  else reslice->SetSlabModeToMin();
}

PlaneReslice::PlaneReslice()
    : reslice_(vtkSmartPointer<vtkImageReslice>::New()), axes_(vtkSmartPointer<vtkMatrix4x4>::New()) {
  reslice_->SetInterpolationModeToLinear();
  reslice_->SetOutputDimensionality(2);
  reslice_->SetOutputScalarType(VTK_FLOAT);  // interpolated HU keep their fractions
  reslice_->SetResliceAxes(axes_);
}

void PlaneReslice::setVolume(const VtkVolume& volume) {
  volume_ = volume;
  reslice_->SetInputData(volume.image);
  double range[2];
  volume.image->GetScalarRange(range);
  reslice_->SetBackgroundLevel(range[0]);
  const double* s = volume.image->GetSpacing();
  smallestSpacingMm_ = std::min({s[0], s[1], s[2]});
  setPlane(plane_, slab_);
}

void PlaneReslice::setPlane(const SlicePlane& plane, const Slab& slab) {
  if (!(slab.thicknessMm >= 0) || !std::isfinite(slab.thicknessMm))
    throw std::invalid_argument("the slab thickness must be zero or positive");
  plane_ = plane;
  slab_ = slab;
  if (!volume_.image) return;
  // Output (x right, y up, z along the normal; mm from the centre) -> LPS -> model coordinates.
  axes_->DeepCopy(resliceAxesInModel(volume_, plane.centreLps, plane.rightLps, plane.upLps, plane.normalLps));
  axes_->Modified();
  reslice_->SetOutputSpacing(plane.pixelMm, plane.pixelMm, 1);
  reslice_->SetOutputOrigin(-0.5 * (plane.width - 1) * plane.pixelMm, -0.5 * (plane.height - 1) * plane.pixelMm, 0);
  reslice_->SetOutputExtent(0, plane.width - 1, 0, plane.height - 1, 0, 0);
  configureSlab(reslice_, slab, smallestSpacingMm_, volume_.volume->rescale.slope < 0);
}

SliceImage PlaneReslice::image() {
  if (!volume_.image) throw std::logic_error("PlaneReslice::image() without a volume");
  reslice_->Update();
  vtkImageData* out = reslice_->GetOutput();
  auto* scalars = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  if (!scalars) throw std::logic_error("vtkImageReslice did not produce float scalars");
  SliceImage image;
  image.width = plane_.width;
  image.height = plane_.height;
  image.values.resize(static_cast<size_t>(image.width) * image.height);
  const float* in = scalars->GetPointer(0);
  // VTK's rows run bottom to top; images (and NRRD viewers) top to bottom.
  for (int row = 0; row < image.height; ++row)
    std::copy_n(in + static_cast<size_t>(image.height - 1 - row) * image.width, image.width,
                image.values.begin() + static_cast<std::ptrdiff_t>(row) * image.width);
  // VTK reslices the stored voxels; the image holds values (HU for CT). The rescale is
  // linear, so a mean or a max of stored voxels maps to the mean or max of values (setPlane
  // swaps max and min for a negative slope).
  volume_.volume->rescale.toValues(image.values.begin(), image.values.end());
  return image;
}

}  // namespace render
