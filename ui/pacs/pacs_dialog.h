// File > Open from PACS (docs/pacs.md, GUI): pick a server from the servers file, query
// studies (patient name with wildcards, ID, date range, modality, accession), browse a
// study's series, and retrieve the selected series (or the whole study) into the local
// cache on a worker thread (ui/pacs/pacs_worker.h) with progress and Cancel. A series already
// complete in the cache opens with no network. Reports (SR) and segmentations (SEG) are
// listed and marked, never opened as volumes: retrieving image series brings the study's
// reports and segmentations with them (ui/pacs/study_objects.h opens those made on the
// series), and retrieving a report or segmentation alone brings the image series it was
// made on. Strings from the server are shown as plain text. Children have objectNames so
// tests can drive the dialog.
#pragma once
#include <QDialog>
#include <QString>
#include <map>
#include <optional>
#include <vector>

#include "pacs/query.h"
#include "pacs/servers_file.h"
#include "ui/pacs/study_objects.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace ui {

class PacsWorker;

class PacsDialog : public QDialog {
  Q_OBJECT
 public:
  PacsDialog(QString serversPath, QString cacheRoot, QWidget* parent = nullptr);
  ~PacsDialog() override;

  PacsWorker* worker() const { return worker_; }
  QString cacheRoot() const;

  // The server's password as pacs::passwordFor finds it ("" without a user, else its
  // variable's value), asking (QInputDialog in password mode, objectName pacsPasswordDialog)
  // when the variable is unset; nullopt when the user declined. *asked: whether it was typed.
  // Also used by Store to PACS.
  static std::optional<QString> askPassword(const pacs::Server& server, QWidget* parent, bool* asked = nullptr);
  // One error dialog (objectName pacsErrorDialog), opened without blocking.
  static void showError(QWidget* parent, const QString& title, const QString& message);

  // Closing while a job runs cancels it and closes when the worker is done, so the GUI
  // thread never waits for the network.
  void done(int result) override;

 signals:
  // A retrieved (or already cached) series or study folder, complete: open it as a folder,
  // then the objects made on the series that opens (ui/pacs/study_objects.h).
  void folderReady(const QString& folder, const std::vector<ui::StudyObject>& objects);

 private:
  void buildUi();
  void loadServers();
  void editServers();
  void search();
  void studySelected();
  void retrieve();
  void fetch();   // retrieves what of plan_ the cache lacks, then finish()
  void finish();  // everything of plan_ cached: find the objects' images, or open
  void markCached();
  QString rowKind(int row) const;  // "" for images, else ui/series/series_kind.h's kind
  const pacs::SeriesRecord* listed(const std::string& seriesUid) const;  // in listed_, else null
  QString describe(const std::string& seriesUid) const;  // "segmentation 'Liver' (series 3)", for messages
  void setBusy(bool busy, const QString& status);
  std::optional<pacs::Server> currentServer() const;
  std::optional<QString> sessionPassword(const pacs::Server& server);  // typed ones kept in passwords_
  void fail(const QString& message);
  void showStudies(const std::vector<pacs::StudyRecord>& studies);
  void showSeries(const QString& studyUid, const std::vector<pacs::SeriesRecord>& series);
  QString selectedStudyUid() const;

  QString serversPath_;
  std::vector<pacs::Server> servers_;
  std::map<std::string, QString> passwords_;  // typed this session, in memory only
  PacsWorker* worker_ = nullptr;
  // What Retrieve and Open is getting: image series to open, and reports and segmentations
  // (series UIDs) to open with them.
  struct Plan {
    QString study;
    std::vector<std::string> images, objects;
  };
  std::optional<Plan> plan_;
  std::vector<pacs::SeriesRecord> listed_;  // the selected study's series, as the table shows them
  bool closeWhenIdle_ = false;

  QComboBox* serverCombo_ = nullptr;
  QLineEdit *patientName_ = nullptr, *patientId_ = nullptr, *dateFrom_ = nullptr, *dateTo_ = nullptr,
            *modality_ = nullptr, *accession_ = nullptr, *cacheFolder_ = nullptr;
  QPushButton *search_ = nullptr, *retrieve_ = nullptr, *cancel_ = nullptr;
  QTableWidget *studies_ = nullptr, *series_ = nullptr;
  QCheckBox* withObjects_ = nullptr;
  QLabel* studyWarning_ = nullptr;  // one study UID listed under several patients
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
};

}  // namespace ui
