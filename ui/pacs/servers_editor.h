// The servers file in the GUI (Open from PACS > Edit Servers): add, edit and remove
// servers, DICOMweb (URL, user, password variable) or DIMSE (host, port, called and
// calling AE titles), saved in the servers file's own form (docs/pacs.md). It never holds
// or writes a password: only the name of the environment variable that does.
#pragma once
#include <QByteArray>
#include <QDialog>
#include <QString>
#include <vector>

#include "pacs/servers_file.h"

class QComboBox;
class QLineEdit;
class QListWidget;
class QSpinBox;
class QStackedWidget;

namespace ui {

// {"servers": [...]} exactly as pacs::readServersFile reads it back.
QByteArray serversJson(const std::vector<pacs::Server>& servers);

class ServersEditor : public QDialog {
  Q_OBJECT
 public:
  // Starts from the file when it exists (a file that does not parse starts empty, saying so).
  explicit ServersEditor(QString path, QWidget* parent = nullptr);

  // Checks the list by reading it back with pacs::readServersFile, then replaces the file
  // atomically (creating its folder); false and *error when either fails.
  bool save(QString* error);
  const std::vector<pacs::Server>& servers() const { return servers_; }

 private:
  void showServer(int row);
  void storeServer(int row);  // the fields -> servers_[row]
  void addServer();
  void removeServer();

  QString path_;
  std::vector<pacs::Server> servers_;
  int shown_ = -1;
  QListWidget* list_ = nullptr;
  QComboBox* protocol_ = nullptr;
  QStackedWidget* pages_ = nullptr;
  QLineEdit *name_ = nullptr, *url_ = nullptr, *user_ = nullptr, *passwordEnv_ = nullptr, *ca_ = nullptr,
            *host_ = nullptr, *calledAet_ = nullptr, *callingAet_ = nullptr;
  QSpinBox* port_ = nullptr;
};

}  // namespace ui
