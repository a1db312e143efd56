// The tests' own trilinear sampling of a voxel grid at LPS points, written without VTK so
// that render::PlaneReslice (vtkImageReslice) is checked against an independent truth.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "io/volume.h"
#include "core/vec3.h"
#include "render/plane_reslice.h"
#include "tests/io/nifti_reference.h"

namespace rendertest {

using core::Vec3;

struct TrilinearField {
  std::array<int64_t, 3> dims{0, 0, 0};
  std::vector<double> values;  // x fastest
  // Continuous index = indexFromLps * lps + indexOffset (an affine map, shear allowed).
  core::Mat3 indexFromLps{};
  Vec3 indexOffset;

  Vec3 index(const Vec3& lps) const;
  // The trilinear interpolation of the eight voxels around lps; empty outside the voxel
  // centres' box (no extrapolation, no border rule to agree on).
  std::optional<double> at(const Vec3& lps) const;
  double minValue() const;
  double maxValue() const;
};

// From a loaded volume: index = (D * diag(spacing))^-1 (lps - origin).
TrilinearField fieldOf(const io::Volume& volume);
// From dcm2niix's NIfTI: LPS -> RAS (x, y negated) -> voxel index through the inverse sform.
TrilinearField fieldOf(const iotest::NiftiReference& nifti);

// A slab's truth: trilinear samples of `field` from -T/2 to +T/2 along the unit normal,
// at most stepMm apart, reduced by max, min or the trapezoid mean. Empty when any sample
// is outside the volume.
std::optional<double> slabAlongNormal(const TrilinearField& field, const Vec3& lps, const Vec3& unitNormal,
                                      double thicknessMm, double stepMm, render::SlabMode mode);

// The q-quantile (0..1) of values, e.g. 0.99 for the p99 error.
double quantile(std::vector<double> values, double q);

}  // namespace rendertest
