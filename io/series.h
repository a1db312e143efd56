// Discovering image series in a folder and loading one of them.
#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/volume.h"

namespace io {
namespace detail {
struct SeriesPlan;  // headers and slice order found by scanFolder (io/series_plan.h)
}

// Every failure the user must see is an io::Error with a one-line message
// (the CLI prints it as "error: <message>").
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SeriesInfo {
  std::string uid;          // SeriesInstanceUID, with a suffix when a UID was split
  std::string description, modality;
  StudyIdentity identity = {};  // from its first file
  core::Grid grid;          // as it will load
  VoxelType voxelType = VoxelType::Int16;  // as it will load (from the headers)
  Rescale rescale;                         // as it will load: value = voxel * slope + intercept
  int images = 0;
  std::vector<std::string> files;
  std::vector<std::string> warnings;
  // Filled by scanFolder so loadSeries need not parse headers again; when empty (a
  // SeriesInfo built by hand) loadSeries re-reads the headers of `files`.
  std::shared_ptr<const detail::SeriesPlan> plan;
};

// progress(fraction 0..1); return false from it to cancel (then io::Cancelled is thrown).
using Progress = std::function<bool(double)>;
struct Cancelled : Error {
  Cancelled() : Error("cancelled") {}
};

// Recursively scans a folder (or one file). Throws io::Error when nothing loadable is found.
std::vector<SeriesInfo> scanFolder(const std::string& path, const Progress& progress = {});

// Loads one series (DICOM, or a single NRRD/MetaImage/NIfTI/raw volume file).
std::shared_ptr<Volume> loadSeries(const SeriesInfo& series, const Progress& progress = {});

}  // namespace io
