// Whose a DICOM Segmentation is (patient, study, Frame of Reference) and its segments'
// numbers and labels: what File > Open Segmentation checks before any voxel is read; and
// the series it was made on, which the PACS browser opens it with.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "io/study_identity.h"

namespace ui {

struct SegHeader {
  io::StudyIdentity identity;  // patient name and ID, study UID, Frame of Reference UID
  std::vector<std::pair<int, std::string>> segments;  // Segment Number, Segment Label
  std::vector<std::string> referencedSeries;  // the image series it was made on (Referenced Series Sequence)
};

// Throws std::runtime_error (one line) when the file is not DICOM or not a Segmentation.
SegHeader readSegHeader(const std::string& path);

}  // namespace ui
