// The reports (SR) and segmentations (SEG) of a study retrieved from a PACS, and what opens
// them with the study's images: which image series each one was made on (a SEG's
// Referenced Series, a report's evidence), read from the cached file, and the queue that
// hands them to File > Open Measurement Report and File > Open Segmentation (the Series
// dock's paths, with their patient, study and Frame of Reference checks) once the series
// they came with is open.
#pragma once
#include <QMetaType>
#include <QObject>
#include <QString>
#include <string>
#include <vector>

namespace ui {

struct StudyObject {
  QString kind;         // "report" or "segmentation" (ui/series/series_kind.h)
  QString file;         // its file in the PACS cache
  QString description;  // its series' description and number, for messages
  std::string studyUid;
  // The image series it names as made on; empty: none named (any series of its study may
  // hold it, and the open paths check the Frame of Reference).
  std::vector<std::string> referencedSeries;

  bool madeOn(const std::string& seriesUid) const;
};

// The objects of one series (each file a report or a segmentation) cached in `folder`.
// Throws std::runtime_error (one line) when the folder holds none or one cannot be read.
std::vector<StudyObject> readStudyObjects(const QString& kind, const QString& folder, const QString& description,
                                          const std::string& studyUid);

// Objects waiting for the series they were retrieved with: when that series opens, those
// made on it are handed on (one document step each); those made on another series are
// named in `notOpened`, so the reader knows what is missing and how to get it.
class PendingObjects : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  void expect(std::vector<StudyObject> objects) { pending_ = std::move(objects); }
  // Call once the next series is open (the one they came with). Objects of another study
  // (the reader opened something else meanwhile) are dropped.
  void seriesOpened(const std::string& studyUid, const std::string& seriesUid);
  void drop() { pending_.clear(); }  // the load failed or was cancelled

 signals:
  void reportChosen(const QString& file);
  void segmentationChosen(const QString& file);
  void notOpened(const QString& message);

 private:
  std::vector<StudyObject> pending_;
};

}  // namespace ui

Q_DECLARE_METATYPE(std::vector<ui::StudyObject>)
