// Minimal NIfTI-1 reader for dcm2niix reference volumes (.nii or .nii.gz), written for the
// tests so the reference does not pass through the code under test (nor through ITK).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "io/volume.h"

namespace iotest {

using Point = std::array<double, 3>;

struct NiftiReference {
  std::array<int, 4> dims{0, 0, 0, 1};  // nx, ny, nz, volumes
  std::array<double, 12> sformRas{};     // rows of the sform, index -> RAS mm
  std::vector<double> values;            // scaled (scl_slope, scl_inter), first volume only
};

// Throws std::runtime_error when the file cannot be read.
NiftiReference readNifti(const std::string& path);

// The eight corner voxel centres in LPS (NIfTI RAS with x and y negated).
std::array<Point, 8> cornersLps(const NiftiReference& nii);
std::array<Point, 8> cornersLps(const core::Grid& g);

// Largest distance from a corner of `a` to the nearest corner of `b` (sets, since dcm2niix
// may flip an axis), in mm.
double cornerSetDistance(const std::array<Point, 8>& a, const std::array<Point, 8>& b);

struct Stats {
  double min = 0, max = 0, sum = 0, mean = 0;
};
Stats statsOf(const std::vector<double>& values);
Stats statsOf(const io::Volume& v);

}  // namespace iotest
