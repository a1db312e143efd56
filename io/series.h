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
  bool localizer = false;       // scout images (ImageType LOCALIZER): listed, not a volume to read
  bool colour = false;          // colour images: listed, cannot be loaded as a volume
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

// A series of DICOM objects without pixels (structured reports, segmentations, presentation
// states, key objects), as a study browser lists them beside the image series.
struct ObjectSeries {
  std::string uid, description, modality, sopClassUid;
  StudyIdentity identity = {};
  std::vector<std::string> files;
};

// Recursively scans a folder (or one file). Throws io::Error when nothing loadable is found.
// `objects`, when given, receives the series of objects without pixels found beside them.
std::vector<SeriesInfo> scanFolder(const std::string& path, const Progress& progress = {},
                                   std::vector<ObjectSeries>* objects = nullptr);

// A small greyscale picture of the series' middle slice (8 bits, row by row, at most
// maxSize pixels on its longer side; window: the slice's 1st to 99th percentile), for a
// series browser. Throws io::Error when it cannot be decoded.
struct Thumbnail {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
};
Thumbnail thumbnail(const SeriesInfo& series, int maxSize = 64);

// Loads one series (DICOM, or a single NRRD/MetaImage/NIfTI/raw volume file).
std::shared_ptr<Volume> loadSeries(const SeriesInfo& series, const Progress& progress = {});

}  // namespace io
