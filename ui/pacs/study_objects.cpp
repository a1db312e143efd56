#include "ui/pacs/study_objects.h"

#include <QDir>
#include <QStringList>
#include <algorithm>
#include <stdexcept>

#include "pacs/sr_reader.h"
#include "ui/segment/seg_identity.h"

namespace ui {

bool StudyObject::madeOn(const std::string& seriesUid) const {
  return referencedSeries.empty() ||
         std::find(referencedSeries.begin(), referencedSeries.end(), seriesUid) != referencedSeries.end();
}

std::vector<StudyObject> readStudyObjects(const QString& kind, const QString& folder, const QString& description,
                                          const std::string& studyUid) {
  if (kind != "report" && kind != "segmentation")
    throw std::runtime_error(("the " + description + " is not a report or a segmentation").toStdString());
  const QStringList files = QDir(folder).entryList({"*.dcm"}, QDir::Files, QDir::Name);
  if (files.isEmpty()) throw std::runtime_error(("no file of the " + description + " in the cache").toStdString());
  std::vector<StudyObject> out;
  for (const QString& name : files) {
    StudyObject o;
    o.kind = kind;
    o.file = QDir(folder).filePath(name);
    o.description = description;
    o.studyUid = studyUid;
    o.referencedSeries = kind == "segmentation" ? readSegHeader(o.file.toStdString()).referencedSeries
                                                : pacs::reportEvidenceSeries(o.file.toStdString());
    out.push_back(std::move(o));
  }
  return out;
}

void PendingObjects::seriesOpened(const std::string& studyUid, const std::string& seriesUid) {
  const std::vector<StudyObject> objects = std::move(pending_);
  pending_.clear();
  QStringList elsewhere;
  for (const StudyObject& o : objects) {
    if (o.studyUid != studyUid) continue;
    if (!o.madeOn(seriesUid)) {
      elsewhere << o.description;
      continue;
    }
    if (o.kind == "report") emit reportChosen(o.file);
    else emit segmentationChosen(o.file);
  }
  if (!elsewhere.isEmpty())
    emit notOpened(QString("Not opened, made on another series of the study: %1. Double-click it in File > Open "
                           "from PACS to open it with its own images.")
                       .arg(elsewhere.join("; ")));
}

}  // namespace ui
