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

struct SeriesPlan {
  std::vector<DicomFileHeader> files;
  std::vector<FrameRef> slices;  // one per k, in k order
  Geometry geometry;
  VoxelType type = VoxelType::Int16;
  std::string volumeFile;  // set instead of the above for NRRD/MetaImage/NIfTI/raw volumes
};

}  // namespace io::detail
