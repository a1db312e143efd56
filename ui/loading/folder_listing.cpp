#include "ui/loading/folder_listing.h"

#include <exception>
#include <utility>

namespace ui {

StudyListing listFolder(const std::string& path, const io::Progress& progress, const std::function<bool()>& cancelled) {
  StudyListing listing;
  listing.series = io::scanFolder(path, progress, &listing.objects);
  for (const io::SeriesInfo& s : listing.series) {
    io::Thumbnail t;
    try {
      if (!s.colour && !cancelled()) t = io::thumbnail(s);
    } catch (const std::exception&) {  // no preview; the series itself may still load
    }
    listing.thumbnails.push_back(std::move(t));
  }
  return listing;
}

size_t largestSeries(const std::vector<io::SeriesInfo>& series) {
  size_t chosen = 0;
  for (size_t i = 1; i < series.size(); ++i)
    if (series[i].images > series[chosen].images) chosen = i;
  return chosen;
}

std::optional<size_t> seriesOpenedUnasked(const std::vector<io::SeriesInfo>& series, bool chooseAutomatically) {
  if (series.empty() || (series.size() > 1 && !chooseAutomatically)) return std::nullopt;
  return largestSeries(series);
}

}  // namespace ui
