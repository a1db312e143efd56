#include "io/series.h"

namespace io {
std::vector<SeriesInfo> scanFolder(const std::string& path, const Progress&) {
  throw Error("no DICOM files in '" + path + "'");
}
std::shared_ptr<Volume> loadSeries(const SeriesInfo& s, const Progress&) {
  throw Error("cannot load series " + s.uid);
}
}  // namespace io
