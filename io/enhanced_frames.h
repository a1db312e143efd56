// Frames of an enhanced multi-frame image from its functional group sequences.
#pragma once
#include <gdcmDataSet.h>

#include <vector>

#include "io/dicom_header.h"

namespace io::detail {

// One FrameHeader per frame from the per-frame functional groups (5200,9230), falling back
// to the shared groups (5200,9229) for every macro a frame does not carry itself.
std::vector<FrameHeader> enhancedFrames(const gdcm::DataSet& ds, int64_t numberOfFrames);

}  // namespace io::detail
