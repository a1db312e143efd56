#include "ui/sr_export.h"

#include <stdexcept>

#include "io/series.h"
#include "pacs/sr_writer.h"

namespace ui {

void writePicksSr(const QString& seriesFolder, const std::string& seriesUid, const std::vector<markups::Point>& picks,
                  const std::vector<ClickToSlice::PickHow>& how, const std::vector<markups::Line>& rulers,
                  const QString& outPath) {
  if (picks.empty() && rulers.empty()) throw std::runtime_error("no picks or rulers to report");
  if (how.size() != picks.size()) throw std::logic_error("one method per pick expected");
  std::string source;
  try {
    for (const io::SeriesInfo& s : io::scanFolder(seriesFolder.toStdString()))
      if (s.uid == seriesUid && !s.files.empty()) source = s.files.front();
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read the series' folder again: " + std::string(e.what()));
  }
  if (source.empty())
    throw std::runtime_error("the open series is not a DICOM series in " + seriesFolder.toStdString() +
                             "; an SR needs its patient, study and Frame of Reference");
  pacs::SrContent content;
  for (size_t i = 0; i < picks.size(); ++i) {
    const core::Vec3& p = picks[i].positionLps;
    content.picks.push_back({{p.x, p.y, p.z}, how[i].method, how[i].position});
  }
  for (const markups::Line& line : rulers) {
    const core::Vec3 &a = line.pointsLps[0], &b = line.pointsLps[1];
    content.rulers.push_back({{a.x, a.y, a.z}, {b.x, b.y, b.z}});
  }
  pacs::writeMeasurementReport(source, content, outPath.toStdString());
}

}  // namespace ui
