// The Series dock: every series of the folder the open study came from, with its number,
// description, modality, images, date and time and a preview of its middle slice. Scouts,
// colour images and objects without pixels (reports, segmentations) are listed and marked,
// not offered as volumes; identical entries are listed once. A click on another volume
// switches to it without rescanning the folder (the study's document, preset and window/
// level stay); a double-click on a report or a segmentation opens it into the study (File >
// Open Measurement Report, File > Open Segmentation).
#pragma once
#include <QDockWidget>
#include <QString>
#include <string>

#include "ui/series/study_listing.h"

class QTableWidget;

namespace ui {

class SeriesBrowser : public QDockWidget {
  Q_OBJECT
 public:
  explicit SeriesBrowser(QWidget* parent);

  void setStudy(const QString& folder, const StudyListing& listing);
  void clearStudy();
  void setCurrent(const std::string& seriesUid);  // the open one, shown bold
  QTableWidget* table() const { return table_; }
  // What each row is: "volume", "scout", "colour", "report", "segmentation", "objects".
  QString kindAt(int row) const;

 signals:
  void seriesChosen(const io::SeriesInfo& series, const QString& folder);
  void reportChosen(const QString& file);
  void segmentationChosen(const QString& file);

 private:
  struct Row {
    QString kind;
    int series = -1;  // index into listing_.series, or -1
    int objects = -1;  // index into listing_.objects, or -1
  };
  void addRow(const Row& row, const QStringList& cells, const io::Thumbnail* preview);

  QTableWidget* table_;
  QString folder_;
  StudyListing listing_;
  std::vector<Row> rows_;
  std::string current_;
};

}  // namespace ui
