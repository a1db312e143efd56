// What scanFolder learnt about one series, kept so loadSeries need not parse headers again.
#pragma once
#include <string>
#include <vector>

#include "io/dicom_header.h"
#include "io/volume.h"

namespace io::detail {

struct FrameRef {
  int file = 0;   // index into SeriesPlan::files
  int frame = 0;  // frame inside that file
};

// Output slice k of a resampled stack: (1 - weight) * source[below] + weight * source[below + 1].
struct SliceBlend {
  int below = 0;
  double weight = 0;
};

struct SeriesPlan {
  std::vector<DicomFileHeader> files;
  std::vector<FrameRef> slices;     // the decoded slices, sorted along the stack
  std::vector<SliceBlend> resample;  // empty: slices are the volume's k slices as they are
  core::Grid grid;
  std::string volumeFile;  // set instead of the above for NRRD/MetaImage/NIfTI/raw volumes
};

}  // namespace io::detail
