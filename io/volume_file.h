// Single-file volumes: NRRD, MetaImage and NIfTI through ITK; the raw files of classic
// visualization data sets through their small headers (Inviwo .dat, Voreen .vvd).
#pragma once
#include <memory>
#include <string>

#include "io/series.h"

namespace io::detail {

bool isVolumeFile(const std::string& path);
// Geometry and description from the header only.
SeriesInfo scanVolumeFile(const std::string& path);
std::shared_ptr<Volume> loadVolumeFile(const SeriesInfo& series, const Progress& progress);

}  // namespace io::detail
