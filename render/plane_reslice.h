// Reslicing a volume on a SlicePlane through VTK (vtkImageReslice, linear interpolation),
// thin or as a slab: the one code path behind the MPR panes' oblique images and
// `sightline-cli reslice`.
#pragma once
#include <vector>

#include <vtkImageReslice.h>
#include <vtkMatrix4x4.h>
#include <vtkSmartPointer.h>

#include "render/slice_plane.h"
#include "render/vtk_volume.h"


namespace render {

enum class SlabMode { Mip, MinIp, Mean };

// thicknessMm 0 is a thin plane. A slab spans [-thickness/2, +thickness/2] along the normal,
// sampled every half of the smallest voxel spacing (or finer, so that both faces are
// sampled); Mean integrates with the trapezoid rule.
struct Slab {
  double thicknessMm = 0;
  SlabMode mode = SlabMode::Mip;
  bool operator==(const Slab& o) const { return thicknessMm == o.thicknessMm && mode == o.mode; }
  bool operator!=(const Slab& o) const { return !(*this == o); }
};

// Slab samples for a thickness: 1 for a thin plane, else enough that neighbours are at most
// stepMm apart, the first and last on the slab's faces.
int slabSampleCount(double thicknessMm, double stepMm);

// Configures a 2D vtkImageReslice for the slab (sample count, spacing along the output z,
// max/min/mean swapped for a negative rescale slope, where the largest value is the
// smallest voxel): the one slab set-up behind PlaneReslice and the MPR panes. The output's
// x and y spacing are kept.
void configureSlab(vtkImageReslice* reslice, const Slab& slab, double smallestSpacingMm, bool negativeSlope);

// The image of a plane, rows top first (row 0 = pixel row 0 of the SlicePlane), in the
// volume's rescaled values (HU for CT) as float.
struct SliceImage {
  int width = 0, height = 0;
  std::vector<float> values;
  float at(int col, int row) const { return values[static_cast<size_t>(row) * width + col]; }
};

class PlaneReslice {
 public:
  PlaneReslice();
  // Outside the volume the image takes the data's minimum (black in any window).
  void setVolume(const VtkVolume& volume);
  void setPlane(const SlicePlane& plane, const Slab& slab = {});
  const SlicePlane& plane() const { return plane_; }
  const Slab& slab() const { return slab_; }
  // The filter, for a pipeline that draws it: its output's x and y are the plane's right
  // and up in mm (origin at the plane's centre), i.e. rows bottom first.
  vtkImageReslice* filter() const { return reslice_; }
  // Runs the reslice and returns the image, rows top first.
  SliceImage image();

 private:
  vtkSmartPointer<vtkImageReslice> reslice_;
  vtkSmartPointer<vtkMatrix4x4> axes_;
  VtkVolume volume_;
  double smallestSpacingMm_ = 1;
  SlicePlane plane_;
  Slab slab_;
};

}  // namespace render
