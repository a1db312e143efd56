#include "ui/measure/sr_export.h"

#include <stdexcept>

#include "pacs/sr_writer.h"

namespace ui {

void writePicksSr(const io::Volume& volume, const std::vector<markups::Point>& picks,
                  const std::vector<PickHow>& how, const std::vector<markups::Line>& rulers,
                  const QString& outPath) {
  if (picks.empty() && rulers.empty()) throw std::runtime_error("no picks or rulers to report");
  if (how.size() != picks.size()) throw std::logic_error("one method per pick expected");
  if (volume.sourceFile.empty())
    throw std::runtime_error("the open series is not a DICOM series; an SR needs its patient, study and Frame of Reference");
  pacs::SrContent content;
  for (size_t i = 0; i < picks.size(); ++i) {
    const core::Vec3& p = picks[i].positionLps;
    content.picks.push_back({{p.x, p.y, p.z}, how[i].method, how[i].position});
  }
  for (const markups::Line& line : rulers) {
    const core::Vec3 &a = line.pointsLps[0], &b = line.pointsLps[1];
    content.rulers.push_back({{a.x, a.y, a.z}, {b.x, b.y, b.z}});
  }
  pacs::writeMeasurementReport(volume.sourceFile, content, outPath.toStdString());
}

}  // namespace ui
