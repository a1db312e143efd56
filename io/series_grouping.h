// Groups DICOM frames into series: by SeriesInstanceUID, split where one UID mixes image
// sizes, orientations, pixel formats, classic/enhanced storage or kinds of image (echo,
// frame type, complex component), as dcm2niix does.
#pragma once
#include <string>
#include <vector>

#include "io/dicom_header.h"
#include "io/series_plan.h"

namespace io::detail {

struct FrameGroup {
  std::string uid;  // SeriesInstanceUID, "-1", "-2"... appended when the UID was split
  std::vector<FrameRef> frames;
};

std::vector<FrameGroup> groupIntoSeries(const std::vector<DicomFileHeader>& files);

}  // namespace io::detail
