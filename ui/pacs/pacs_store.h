// File > Store Picks to PACS: the session's picks as a DICOM SR (ui/measure/sr_export.h), and only
// that file, sent to a server of the servers file (STOW-RS or C-STORE) on the worker thread;
// a result dialog (objectName pacsStoreResultDialog) or the error dialog.
#pragma once
#include <QObject>
#include <QString>
#include <QTemporaryDir>
#include <functional>
#include <memory>

namespace ui {

class PacsWorker;

class PacsStore : public QObject {
  Q_OBJECT
 public:
  PacsStore(QString serversPath, QWidget* window);

  // Asks which server (QInputDialog, objectName storeServerDialog), then writes the report
  // with writeSr(path) into a temporary folder of its own and sends that file there.
  // writeSr throws std::exception (one line) when there is nothing to report.
  void chooseServerAndStore(const std::function<void(const QString& path)>& writeSr);
  bool busy() const;

 signals:
  void finished(bool ok);

 private:
  QString serversPath_;
  QWidget* window_;
  PacsWorker* worker_;
  std::unique_ptr<QTemporaryDir> reportDir_;  // the report being sent
};

}  // namespace ui
