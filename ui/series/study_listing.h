// What a folder scan found, for the Series browser: the image series (with a preview of each
// one's middle slice where it can be decoded) and the series of objects without pixels
// (reports, segmentations) beside them.
#pragma once
#include <vector>

#include "io/series.h"

namespace ui {

struct StudyListing {
  std::vector<io::SeriesInfo> series;
  std::vector<io::Thumbnail> thumbnails;  // one per series; empty pixels: no preview
  std::vector<io::ObjectSeries> objects;
};

}  // namespace ui
