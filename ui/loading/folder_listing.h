// What a scan of a folder gives the window: the study listing for the Series dock, and which
// series opens without asking the reader. LoadWorker's scan and the start-up prefetch
// (ui/loading/folder_prefetch) share them, so both list and choose alike.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/series.h"
#include "ui/series/study_listing.h"

namespace ui {

// io::scanFolder (throws as it does) with a preview of each greyscale series; previews stop
// being made once cancelled() says so.
StudyListing listFolder(const std::string& path, const io::Progress& progress, const std::function<bool()>& cancelled);

// The series with the most images (the first of equals): what opens unasked when a folder
// holds several and the window chooses automatically, and the chooser's default otherwise.
size_t largestSeries(const std::vector<io::SeriesInfo>& series);

// The series that opens without asking: the only one, or with chooseAutomatically the
// largest; none where the reader would be asked or there is nothing to open.
std::optional<size_t> seriesOpenedUnasked(const std::vector<io::SeriesInfo>& series, bool chooseAutomatically);

}  // namespace ui
