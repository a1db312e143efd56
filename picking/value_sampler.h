// Data values (HU for CT) at continuous voxel indices: the stored voxels read as the
// renderer's texture reads them (VoxelSampler, trilinear or nearest) and mapped through the
// volume's one rescale. Every consumer of values at a point uses it (the trace's recentring,
// the curved reformat), so a value is the same wherever it is shown; the picker classifies in
// voxel units for speed and converts its reported values with the same Rescale.
#pragma once
#include "picking/rescale.h"
#include "picking/scene.h"
#include "picking/voxel_sampler.h"

namespace picking {

template <class T>
struct ValueSampler {
  VoxelSampler<T> voxels;
  Rescale rescale;

  explicit ValueSampler(const VolumeView& v) : voxels(v), rescale(v.rescale) {}

  const int* dims() const { return voxels.dims; }
  double linear(double x, double y, double z) const { return rescale.value(voxels.linear(x, y, z)); }
  double nearest(double x, double y, double z) const { return rescale.value(voxels.nearest(x, y, z)); }
  double at(Interpolation interpolation, double x, double y, double z) const {
    return interpolation == Interpolation::Linear ? linear(x, y, z) : nearest(x, y, z);
  }
};

}  // namespace picking
