#include "ui/pacs/servers_editor.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTemporaryDir>
#include <QVBoxLayout>

namespace ui {

namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

QLineEdit* field(const char* name, QWidget* parent) {
  auto* e = new QLineEdit(parent);
  e->setObjectName(name);
  return e;
}

}  // namespace

QByteArray serversJson(const std::vector<pacs::Server>& servers) {
  QJsonArray list;
  for (const pacs::Server& s : servers) {
    QJsonObject o{{"name", q(s.name)}};
    if (s.dimse) {
      o["dimse"] = QJsonObject{{"host", q(s.dimse->host)},
                               {"port", s.dimse->port},
                               {"called-aet", q(s.dimse->calledAet)},
                               {"calling-aet", q(s.dimse->callingAet)}};
    } else {
      o["dicomweb"] = q(s.dicomweb);
      if (!s.user.empty()) o["user"] = q(s.user);
      if (!s.passwordEnv.empty()) o["password-env"] = q(s.passwordEnv);
      if (!s.caCertificates.empty()) o["ca-certificates"] = q(s.caCertificates);
    }
    list.append(o);
  }
  return QJsonDocument(QJsonObject{{"servers", list}}).toJson(QJsonDocument::Indented);
}

ServersEditor::ServersEditor(QString path, QWidget* parent) : QDialog(parent), path_(std::move(path)) {
  setObjectName("serversEditor");
  setWindowTitle("PACS Servers");
  QString note = QString("Servers file: %1").arg(path_);
  if (QFileInfo::exists(path_)) {
    try {
      servers_ = pacs::readServersFile(path_.toStdString());
    } catch (const std::exception& e) {
      note = QString::fromStdString(e.what()) + "\nSaving replaces it.";
    }
  }

  auto* layout = new QVBoxLayout(this);
  auto* noteLabel = new QLabel(note, this);
  noteLabel->setTextFormat(Qt::PlainText);
  noteLabel->setWordWrap(true);
  layout->addWidget(noteLabel);
  auto* body = new QHBoxLayout;
  auto* left = new QVBoxLayout;
  list_ = new QListWidget(this);
  list_->setObjectName("serverList");
  auto* add = new QPushButton("Add", this);
  add->setObjectName("addServerButton");
  auto* remove = new QPushButton("Remove", this);
  remove->setObjectName("removeServerButton");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add);
  buttons->addWidget(remove);
  left->addWidget(list_, 1);
  left->addLayout(buttons);
  body->addLayout(left);

  auto* right = new QVBoxLayout;
  auto* common = new QFormLayout;
  name_ = field("serverNameEdit", this);
  protocol_ = new QComboBox(this);
  protocol_->setObjectName("protocolCombo");
  protocol_->addItems({"DICOMweb", "DIMSE"});
  common->addRow("Name:", name_);
  common->addRow("Protocol:", protocol_);
  right->addLayout(common);
  pages_ = new QStackedWidget(this);
  auto* web = new QWidget(pages_);
  auto* webForm = new QFormLayout(web);
  url_ = field("dicomwebUrlEdit", web);
  url_->setPlaceholderText("http://host:8042/dicom-web");
  user_ = field("userEdit", web);
  passwordEnv_ = field("passwordEnvEdit", web);
  passwordEnv_->setPlaceholderText("environment variable holding the password (empty: ask)");
  ca_ = field("caCertificatesEdit", web);
  ca_->setPlaceholderText("optional PEM file for https");
  webForm->addRow("DICOMweb URL:", url_);
  webForm->addRow("User:", user_);
  webForm->addRow("Password variable:", passwordEnv_);
  webForm->addRow("CA certificates:", ca_);
  auto* dimse = new QWidget(pages_);
  auto* dimseForm = new QFormLayout(dimse);
  host_ = field("hostEdit", dimse);
  port_ = new QSpinBox(dimse);
  port_->setObjectName("portSpin");
  port_->setRange(1, 65535);
  calledAet_ = field("calledAetEdit", dimse);
  callingAet_ = field("callingAetEdit", dimse);
  for (QLineEdit* aet : {calledAet_, callingAet_}) aet->setMaxLength(16);
  dimseForm->addRow("Host:", host_);
  dimseForm->addRow("Port:", port_);
  dimseForm->addRow("Called AE title:", calledAet_);
  dimseForm->addRow("Calling AE title:", callingAet_);
  pages_->addWidget(web);
  pages_->addWidget(dimse);
  right->addWidget(pages_);
  auto* hint = new QLabel("Passwords are never saved: the file names an environment variable, or Sightline asks.", this);
  hint->setWordWrap(true);
  right->addWidget(hint);
  right->addStretch(1);
  body->addLayout(right, 1);
  layout->addLayout(body, 1);

  auto* box = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
  box->button(QDialogButtonBox::Save)->setObjectName("saveServersButton");
  layout->addWidget(box);

  connect(protocol_, qOverload<int>(&QComboBox::currentIndexChanged), pages_, &QStackedWidget::setCurrentIndex);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    storeServer(shown_);
    showServer(row);
  });
  connect(name_, &QLineEdit::textChanged, this, [this](const QString& text) {
    if (QListWidgetItem* item = list_->item(shown_)) item->setText(text);
  });
  connect(add, &QPushButton::clicked, this, &ServersEditor::addServer);
  connect(remove, &QPushButton::clicked, this, &ServersEditor::removeServer);
  connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(box, &QDialogButtonBox::accepted, this, [this] {
    QString error;
    if (save(&error)) accept();
    else QMessageBox::warning(this, "PACS Servers", error);
  });

  for (const pacs::Server& s : servers_) list_->addItem(q(s.name));
  if (!servers_.empty()) list_->setCurrentRow(0);
  else showServer(-1);
  resize(720, 420);
}

void ServersEditor::showServer(int row) {
  shown_ = row;
  const bool valid = row >= 0 && row < int(servers_.size());
  for (QWidget* w : std::initializer_list<QWidget*>{name_, protocol_, pages_}) w->setEnabled(valid);
  const pacs::Server s = valid ? servers_[size_t(row)] : pacs::Server{};
  name_->setText(q(s.name));
  protocol_->setCurrentIndex(s.dimse ? 1 : 0);
  url_->setText(q(s.dicomweb));
  user_->setText(q(s.user));
  passwordEnv_->setText(q(s.passwordEnv));
  ca_->setText(q(s.caCertificates));
  const pacs::DimseEndpoint d = s.dimse.value_or(pacs::DimseEndpoint{});
  host_->setText(q(d.host));
  port_->setValue(d.port);
  calledAet_->setText(q(d.calledAet));
  callingAet_->setText(q(d.callingAet));
}

void ServersEditor::storeServer(int row) {
  if (row < 0 || row >= int(servers_.size())) return;
  pacs::Server s;
  s.name = name_->text().trimmed().toStdString();
  if (protocol_->currentIndex() == 1) {
    s.dimse = pacs::DimseEndpoint{host_->text().trimmed().toStdString(), port_->value(),
                                  calledAet_->text().trimmed().toStdString(), callingAet_->text().trimmed().toStdString()};
  } else {
    s.dicomweb = url_->text().trimmed().toStdString();
    s.user = user_->text().trimmed().toStdString();
    s.passwordEnv = passwordEnv_->text().trimmed().toStdString();
    s.caCertificates = ca_->text().trimmed().toStdString();
  }
  servers_[size_t(row)] = std::move(s);
}

void ServersEditor::addServer() {
  storeServer(shown_);
  pacs::Server s;
  s.name = "server " + std::to_string(servers_.size() + 1);
  servers_.push_back(s);
  list_->addItem(q(s.name));
  list_->setCurrentRow(int(servers_.size()) - 1);
  name_->setFocus();
  name_->selectAll();
}

void ServersEditor::removeServer() {
  const int row = shown_;
  if (row < 0 || row >= int(servers_.size())) return;
  shown_ = -1;  // nothing to store back
  servers_.erase(servers_.begin() + row);
  delete list_->takeItem(row);
  showServer(list_->currentRow());
}

bool ServersEditor::save(QString* error) {
  storeServer(shown_);
  const QByteArray json = serversJson(servers_);
  // Read back by the same reader the CLI uses, so a saved file is one it accepts.
  QTemporaryDir check;
  QSaveFile probe(check.filePath("servers.json"));
  if (!check.isValid() || !probe.open(QIODevice::WriteOnly) || probe.write(json) != json.size() || !probe.commit()) {
    *error = "cannot check the servers: no temporary folder";
    return false;
  }
  try {
    pacs::readServersFile(check.filePath("servers.json").toStdString());
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what()).replace(check.filePath("servers.json"), "the servers");
    return false;
  }
  QDir().mkpath(QFileInfo(path_).absolutePath());
  QSaveFile file(path_);
  if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit()) {
    *error = QString("cannot write %1: %2").arg(path_, file.errorString());
    return false;
  }
  return true;
}

}  // namespace ui
