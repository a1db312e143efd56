// Turns the frames of one series into a regular (possibly sheared) voxel grid in LPS:
// sorts along the slice normal, derives spacing from positions, detects duplicates, 4D,
// uneven gaps and gantry tilt. See docs/io.md for the decisions.
#pragma once
#include <string>
#include <vector>

#include "io/dicom_header.h"
#include "io/series_plan.h"
#include "io/volume.h"

namespace io::detail {

struct StackLayout {
  core::Grid grid;
  std::vector<FrameRef> slices;      // sorted along the stack, one per position
  std::vector<SliceBlend> resample;  // set when gaps are uneven (see SeriesPlan)
  std::vector<std::string> warnings;
};

StackLayout layoutStack(const std::vector<DicomFileHeader>& files, const std::vector<FrameRef>& frames);

}  // namespace io::detail
