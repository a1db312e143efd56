// Loading the series a picking command works on (--series UID, else the only/first one).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "io/volume.h"

namespace cli {

// Scans dir and loads the series with seriesUid (empty: the first, with a warning on
// stderr naming it when there are several). Throws io::Error / std::runtime_error.
// files: when given, receives the chosen series' files (segment --seg references them).
std::shared_ptr<io::Volume> loadPickVolume(const std::string& dir, const std::string& seriesUid,
                                           std::vector<std::string>* files = nullptr);

// The GUI's default sample distance for a volume: its smallest voxel spacing.
double defaultSampleDistanceMm(const io::Volume& volume);

}  // namespace cli
