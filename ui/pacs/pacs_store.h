// File > Store Picks to PACS and Store Segment to PACS: one file written for the purpose (the
// picks as a DICOM SR, ui/measure/sr_export.h; a segment as a DICOM SEG), and only that file,
// sent to a server of the servers file (STOW-RS or C-STORE) on the worker thread; a result
// dialog (objectName pacsStoreResultDialog) or the error dialog.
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

  // Asks which server (QInputDialog, objectName storeServerDialog; `what` says what is sent,
  // e.g. "the picks as a DICOM SR"), then writes the file with write(path) into a temporary
  // folder of its own under fileName and sends that file there. write throws std::exception
  // (one line) when there is nothing to send.
  void chooseServerAndStore(const QString& what, const QString& fileName,
                            const std::function<void(const QString& path)>& write);
  bool busy() const;

 signals:
  void finished(bool ok);

 private:
  QString serversPath_;
  QWidget* window_;
  PacsWorker* worker_;
  std::unique_ptr<QTemporaryDir> reportDir_;  // the file being sent
  QString what_;
};

}  // namespace ui
