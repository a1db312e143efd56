#include "io/series_grouping.h"

#include <cmath>
#include <map>
#include <sstream>

namespace io::detail {
namespace {

// Orientation cosines equal to 1e-3 count as one orientation (scanner rounding). Mosaics
// split by their tile count (one slice count per volume).
std::string splitKey(const DicomFileHeader& f, const FrameHeader& frame) {
  std::ostringstream key;
  key << f.pixels.rows << 'x' << f.pixels.columns << '|' << f.pixels.bitsAllocated << '/'
      << f.pixels.samplesPerPixel << '|' << (f.enhanced ? 'E' : 'C') << f.mosaic.tiles << '|';
  for (double c : frame.orientation) key << std::lround(c * 1000) << ',';
  key << '|' << frame.kindKey;
  return key.str();
}

}  // namespace

std::vector<FrameGroup> groupIntoSeries(const std::vector<DicomFileHeader>& files) {
  // uid -> split key -> frames, in order of first appearance.
  std::map<std::string, std::vector<std::pair<std::string, FrameGroup>>> byUid;
  std::vector<std::string> uidOrder;
  for (size_t i = 0; i < files.size(); ++i) {
    const DicomFileHeader& f = files[i];
    auto [it, inserted] = byUid.try_emplace(f.seriesUid);
    if (inserted) uidOrder.push_back(f.seriesUid);
    for (const FrameHeader& frame : f.frames) {
      const std::string key = splitKey(f, frame);
      auto& parts = it->second;
      auto part = parts.begin();
      while (part != parts.end() && part->first != key) ++part;
      if (part == parts.end()) {
        parts.push_back({key, FrameGroup{f.seriesUid, {}}});
        part = parts.end() - 1;
      }
      part->second.frames.push_back(FrameRef{int(i), frame.frameIndex});
    }
  }
  std::vector<FrameGroup> groups;
  for (const std::string& uid : uidOrder) {
    auto& parts = byUid[uid];
    for (size_t p = 0; p < parts.size(); ++p) {
      FrameGroup g = std::move(parts[p].second);
      if (parts.size() > 1) g.uid += "-" + std::to_string(p + 1);
      groups.push_back(std::move(g));
    }
  }
  return groups;
}

}  // namespace io::detail
