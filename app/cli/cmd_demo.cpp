// sightline-cli demo OUTDIR: writes the built-in demo study (phantom::demoStudy(), an
// abdominal CT in HU) as one DICOM series. Never writes into a non-empty folder.
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "cli/commands.h"
#include "phantom/anatomy.h"
#include "phantom/dicom_writer.h"

namespace fs = std::filesystem;

int cli::runDemo(const Args& args) {
  if (args.size() != 1 || args[0].empty() || args[0][0] == '-') {
    std::fprintf(stderr, "error: usage: sightline-cli demo OUTDIR\n");
    return 2;
  }
  const fs::path out = args[0];
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) {
      std::fprintf(stderr, "error: '%s' exists and is not a directory\n", out.c_str());
      return 1;
    }
    if (!fs::is_empty(out, ec)) {
      std::fprintf(stderr, "error: '%s' is not empty; choose a new or empty directory\n", out.c_str());
      return 1;
    }
  }
  fs::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "error: cannot create '%s': %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }

  // Stored as most CT scanners do: unsigned 12 bits, HU = stored - 1024.
  phantom::SeriesOptions options;
  options.signedPixels = false;
  options.bitsStored = 12;
  options.rescaleIntercept = -1024;
  options.seriesDescription = "Sightline demo: abdominal CT phantom";
  const phantom::Voxels voxels = phantom::demoStudy();
  const phantom::SeriesTruth truth = phantom::writeSeries(voxels, options, out.string());
  const core::Grid& g = truth.grid;
  std::printf("wrote %zu files to %s: CT %lldx%lldx%lld, %gx%gx%g mm, series %s\n", truth.files.size(),
              out.c_str(), static_cast<long long>(g.dims[0]), static_cast<long long>(g.dims[1]),
              static_cast<long long>(g.dims[2]), g.spacingMm.x, g.spacingMm.y,
              g.spacingMm.z, truth.seriesUid.c_str());
  return 0;
}
