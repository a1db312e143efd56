#include "cli/volume_loading.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "cli/terminal_text.h"
#include "io/series.h"

namespace cli {

std::shared_ptr<io::Volume> loadPickVolume(const std::string& dir, const std::string& seriesUid,
                                           std::vector<std::string>* files) {
  const std::vector<io::SeriesInfo> series = io::scanFolder(dir);
  if (series.empty()) throw std::runtime_error("no image series found in " + terminalSafe(dir));
  const io::SeriesInfo* chosen = &series.front();
  if (!seriesUid.empty()) {
    const auto it = std::find_if(series.begin(), series.end(), [&](const io::SeriesInfo& s) { return s.uid == seriesUid; });
    if (it == series.end()) throw std::runtime_error("no series with UID " + shownUid(seriesUid) + " in " + terminalSafe(dir));
    chosen = &*it;
  } else if (series.size() > 1) {
    // The UID comes from a header: escaped, and marked when it is not a valid UID.
    std::fprintf(stderr, "warning: %zu series in %s; using %s (choose one with --series UID)\n", series.size(),
                 terminalSafe(dir).c_str(), shownUid(chosen->uid).c_str());
  }
  if (files) *files = chosen->files;
  std::shared_ptr<io::Volume> volume = io::loadSeries(*chosen);
  if (!volume || volume->voxelCount() == 0) throw std::runtime_error("series " + shownUid(chosen->uid) + " holds no voxels");
  // What the loader had to assume (tilt, gaps, 4D, ...) bears on the pick: say it, on stderr
  // so that --json output stays one JSON document.
  for (const std::string& w : volume->warnings) std::fprintf(stderr, "warning: %s\n", cli::terminalSafe(w).c_str());
  return volume;
}

double defaultSampleDistanceMm(const io::Volume& volume) {
  const auto& s = volume.grid.spacingMm;
  return std::max(1e-3, std::min({s[0], s[1], s[2]}));
}

}  // namespace cli
