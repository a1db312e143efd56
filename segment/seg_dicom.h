// A label as a DICOM Segmentation (binary, DCMTK's dcmseg): one frame per labelled slice of
// each segment, on the source series' grid (its orientation, spacing and slice positions),
// each frame derived from the source image of its slice; patient, study and Frame of
// Reference copied from the source files. And reading one back onto a grid.
#pragma once
#include <string>
#include <vector>

#include "segment/label_map.h"

namespace segment {

struct SegmentInfo {
  uint8_t label = 1;
  std::string name = "Segment 1";
};

// sourceFiles: the series' single-frame DICOM files (any order: each is placed on its slice
// by ImagePositionPatient). Throws std::runtime_error (one line) when a labelled slice has no
// source image, a file cannot be read, or the file cannot be written; writes beside the path
// and renames, so a failure leaves nothing.
void writeSegmentation(const std::string& path, const LabelMap& map, const std::vector<SegmentInfo>& segments,
                       const std::vector<std::string>& sourceFiles);

// Every frame placed on grid by its ImagePositionPatient: voxel = its segment number.
LabelMap readSegmentation(const std::string& path, const core::Grid& grid);

}  // namespace segment
