#include "ui/pacs/pacs_store.h"

#include <QFileInfo>
#include <QInputDialog>
#include <QMessageBox>
#include <QWidget>

#include "pacs/servers_file.h"
#include "ui/pacs/pacs_dialog.h"
#include "ui/pacs/pacs_worker.h"

namespace ui {

PacsStore::PacsStore(QString serversPath, QWidget* window)
    : QObject(window), serversPath_(std::move(serversPath)), window_(window), worker_(new PacsWorker(this)) {
  setObjectName("pacsStore");
  connect(worker_, &PacsWorker::stored, this, [this](int accepted) {
    reportDir_.reset();
    auto* box = new QMessageBox(QMessageBox::Information, "Store to PACS",
                                QString("The server accepted %1 (%2 file).").arg(what_).arg(accepted), QMessageBox::Ok,
                                window_);
    box->setObjectName("pacsStoreResultDialog");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    emit finished(true);
  });
  connect(worker_, &PacsWorker::failed, this, [this](const QString& message) {
    reportDir_.reset();
    PacsDialog::showError(window_, "Store to PACS", message);
    emit finished(false);
  });
}

bool PacsStore::busy() const { return worker_->busy(); }

void PacsStore::chooseServerAndStore(const QString& what, const QString& fileName,
                                     const std::function<void(const QString& path)>& write) {
  if (worker_->busy()) return;
  std::vector<pacs::Server> servers;
  try {
    if (!QFileInfo::exists(serversPath_))
      throw std::runtime_error("no servers file yet (" + serversPath_.toStdString() +
                               "): add a server in File > Open from PACS > Edit Servers");
    servers = pacs::readServersFile(serversPath_.toStdString());
    if (servers.empty()) throw std::runtime_error("the servers file lists no server");
  } catch (const std::exception& e) {
    PacsDialog::showError(window_, "Store to PACS", QString::fromStdString(e.what()));
    return;
  }
  QInputDialog ask(window_);
  ask.setObjectName("storeServerDialog");
  ask.setWindowTitle("Store to PACS");
  ask.setLabelText(QString("Send %1 to:").arg(what));
  QStringList names;
  for (const pacs::Server& s : servers) names << QString::fromStdString(s.name);
  ask.setComboBoxItems(names);
  if (ask.exec() != QDialog::Accepted) return;
  const pacs::Server& server = servers[size_t(std::max(0, int(names.indexOf(ask.textValue()))))];

  reportDir_ = std::make_unique<QTemporaryDir>();
  what_ = what;
  const QString path = reportDir_->filePath(fileName);
  try {
    if (!reportDir_->isValid()) throw std::runtime_error("no temporary folder for the file to send");
    write(path);
  } catch (const std::exception& e) {
    reportDir_.reset();
    PacsDialog::showError(window_, "Store to PACS", QString::fromStdString(e.what()));
    return;
  }
  const auto password = PacsDialog::askPassword(server, window_);
  if (!password) {
    reportDir_.reset();
    return;
  }
  worker_->store(server, *password, {path});
}

}  // namespace ui
