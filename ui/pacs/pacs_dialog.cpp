#include "ui/pacs/pacs_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <map>
#include <set>

#include "pacs/password.h"
#include "ui/document/identity_text.h"
#include "ui/pacs/pacs_cache.h"
#include "ui/pacs/pacs_worker.h"
#include "ui/pacs/servers_editor.h"
#include "ui/series/series_kind.h"

namespace ui {

namespace {

const char* kCacheSetting = "pacs/cacheFolder";
const char* kServerSetting = "pacs/server";
constexpr int kKindRole = Qt::UserRole + 1;  // a series row's kind (rowKind)
enum SeriesColumn { Number, Modality, Description, Images, Cache, Kind };

QLineEdit* lineEdit(const char* name, const QString& placeholder, QWidget* parent) {
  auto* edit = new QLineEdit(parent);
  edit->setObjectName(name);
  edit->setPlaceholderText(placeholder);
  edit->setClearButtonEnabled(true);
  return edit;
}

QTableWidget* table(const char* name, const QStringList& headers, QWidget* parent) {
  auto* t = new QTableWidget(0, headers.size(), parent);
  t->setObjectName(name);
  t->setHorizontalHeaderLabels(headers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->verticalHeader()->hide();
  t->horizontalHeader()->setStretchLastSection(true);
  return t;
}

// Item text is never interpreted as rich text: untrusted server strings are safe here.
QTableWidgetItem* cell(const QString& text) { return new QTableWidgetItem(text); }
QTableWidgetItem* cell(const std::string& text) { return cell(QString::fromStdString(text)); }
QTableWidgetItem* count(int n) {
  auto* item = cell(n < 0 ? QString("?") : QString::number(n));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

// YYYYMMDD -> YYYY-MM-DD for reading; anything else as it came.
QString displayDate(const std::string& d) {
  const QString s = QString::fromStdString(d);
  return s.size() == 8 ? QString("%1-%2-%3").arg(s.left(4), s.mid(4, 2), s.right(2)) : s;
}

}  // namespace

PacsDialog::PacsDialog(QString serversPath, QString cacheRoot, QWidget* parent)
    : QDialog(parent), serversPath_(std::move(serversPath)), worker_(new PacsWorker(this)) {
  setObjectName("pacsDialog");
  setWindowTitle("Open from PACS");
  qRegisterMetaType<std::vector<ui::StudyObject>>();
  buildUi();
  QSettings settings;
  cacheFolder_->setText(settings.value(kCacheSetting, cacheRoot).toString());
  loadServers();

  connect(worker_, &PacsWorker::studiesFound, this, [this](const std::vector<pacs::StudyRecord>& s) {
    setBusy(false, QString("%1 studies").arg(s.size()));
    showStudies(s);
  });
  connect(worker_, &PacsWorker::seriesFound, this, [this](const QString& study, const std::vector<pacs::SeriesRecord>& s) {
    setBusy(false, QString("%1 series").arg(s.size()));
    showSeries(study, s);
  });
  connect(worker_, &PacsWorker::progress, this, [this](int received, int expected) {
    progress_->setRange(0, std::max(expected, 0));  // 0..0: busy indicator when the total is unknown
    progress_->setValue(received);
    progress_->setFormat(expected < 0 ? QString("%1 images").arg(received)
                                      : QString("%1 / %2 images").arg(received).arg(expected));
  });
  connect(worker_, &PacsWorker::retrieved, this, [this](int images, int newImages) {
    setBusy(false, QString("Retrieved: %1 images (%2 new)").arg(images).arg(newImages));
    markCached();
    if (closeWhenIdle_) plan_.reset();
    else if (plan_) finish();
  });
  connect(worker_, &PacsWorker::cancelled, this, [this](int received) {
    plan_.reset();
    setBusy(false, QString("Cancelled after %1 images; the cache keeps them and Retrieve completes the rest. "
                           "Nothing was opened.")
                       .arg(received));
  });
  connect(worker_, &PacsWorker::failed, this, &PacsDialog::fail);
}

PacsDialog::~PacsDialog() = default;

void PacsDialog::done(int result) {
  if (!worker_->busy()) {
    QDialog::done(result);
    return;
  }
  closeWhenIdle_ = true;
  worker_->cancel();
  status_->setText("Cancelling, then closing...");
}

QString PacsDialog::cacheRoot() const { return QDir::cleanPath(cacheFolder_->text().trimmed()); }

void PacsDialog::buildUi() {
  auto* layout = new QVBoxLayout(this);

  auto* serverRow = new QHBoxLayout;
  serverCombo_ = new QComboBox(this);
  serverCombo_->setObjectName("serverCombo");
  serverCombo_->setMinimumWidth(220);
  auto* edit = new QPushButton("Edit Servers...", this);
  edit->setObjectName("editServersButton");
  connect(edit, &QPushButton::clicked, this, &PacsDialog::editServers);
  serverRow->addWidget(new QLabel("Server:", this));
  serverRow->addWidget(serverCombo_, 1);
  serverRow->addWidget(edit);
  layout->addLayout(serverRow);

  auto* form = new QFormLayout;
  patientName_ = lineEdit("patientNameEdit", "e.g. Doe* (wildcards * and ?)", this);
  patientId_ = lineEdit("patientIdEdit", "", this);
  dateFrom_ = lineEdit("dateFromEdit", "YYYYMMDD", this);
  dateTo_ = lineEdit("dateToEdit", "YYYYMMDD", this);
  modality_ = lineEdit("modalityEdit", "e.g. CT", this);
  accession_ = lineEdit("accessionEdit", "", this);
  auto* dates = new QHBoxLayout;
  dates->addWidget(dateFrom_);
  dates->addWidget(new QLabel("to", this));
  dates->addWidget(dateTo_);
  form->addRow("Patient name:", patientName_);
  form->addRow("Patient ID:", patientId_);
  form->addRow("Study date:", dates);
  form->addRow("Modality:", modality_);
  form->addRow("Accession:", accession_);
  layout->addLayout(form);
  search_ = new QPushButton("Search", this);
  search_->setObjectName("searchButton");
  search_->setDefault(true);
  connect(search_, &QPushButton::clicked, this, &PacsDialog::search);
  for (QLineEdit* e : {patientName_, patientId_, dateFrom_, dateTo_, modality_, accession_})
    connect(e, &QLineEdit::returnPressed, this, &PacsDialog::search);
  layout->addWidget(search_, 0, Qt::AlignRight);

  auto* split = new QSplitter(Qt::Vertical, this);
  studies_ = table("studyTable", {"Patient name", "Patient ID", "Date", "Description", "Modalities", "Series", "Images"}, split);
  studies_->setSelectionMode(QAbstractItemView::SingleSelection);
  series_ = table("seriesTable", {"Number", "Modality", "Description", "Images", "Cache", "Kind"}, split);
  series_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  split->addWidget(studies_);
  split->addWidget(series_);
  layout->addWidget(split, 1);
  studyWarning_ = new QLabel(this);
  studyWarning_->setObjectName("studyWarningLabel");
  studyWarning_->setTextFormat(Qt::PlainText);
  studyWarning_->setWordWrap(true);
  studyWarning_->setStyleSheet("color: #c05000;");
  studyWarning_->hide();
  layout->addWidget(studyWarning_);
  withObjects_ = new QCheckBox("Open the study's measurement reports and segmentations with its images", this);
  withObjects_->setObjectName("openObjectsCheck");
  withObjects_->setToolTip("Retrieve the study's SR and SEG series too, and open those made on the series that opens");
  withObjects_->setChecked(true);
  layout->addWidget(withObjects_);
  connect(studies_, &QTableWidget::itemSelectionChanged, this, &PacsDialog::studySelected);
  connect(series_, &QTableWidget::cellDoubleClicked, this, &PacsDialog::retrieve);

  auto* cacheRow = new QHBoxLayout;
  cacheFolder_ = new QLineEdit(this);
  cacheFolder_->setObjectName("cacheFolderEdit");
  connect(cacheFolder_, &QLineEdit::editingFinished, this,
          [this] { QSettings().setValue(kCacheSetting, cacheRoot()); });
  auto* browse = new QPushButton("Browse...", this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, "PACS Cache Folder", cacheRoot());
    if (dir.isEmpty()) return;
    cacheFolder_->setText(dir);
    QSettings().setValue(kCacheSetting, cacheRoot());
  });
  cacheRow->addWidget(new QLabel("Cache folder:", this));
  cacheRow->addWidget(cacheFolder_, 1);
  cacheRow->addWidget(browse);
  layout->addLayout(cacheRow);

  auto* actions = new QHBoxLayout;
  progress_ = new QProgressBar(this);
  progress_->setObjectName("retrieveProgress");
  progress_->setTextVisible(true);
  progress_->setFormat(QString());  // "received / expected images" while retrieving
  progress_->setValue(0);
  retrieve_ = new QPushButton("Retrieve and Open", this);
  retrieve_->setObjectName("retrieveButton");
  retrieve_->setToolTip("Retrieve the selected series (none selected: the whole study) and open it; a report or "
                        "segmentation opens with the images it was made on");
  connect(retrieve_, &QPushButton::clicked, this, &PacsDialog::retrieve);
  cancel_ = new QPushButton("Cancel", this);
  cancel_->setObjectName("cancelRetrieveButton");
  cancel_->setEnabled(false);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    worker_->cancel();
    status_->setText("Cancelling...");
  });
  auto* close = new QPushButton("Close", this);
  connect(close, &QPushButton::clicked, this, &QDialog::reject);
  actions->addWidget(progress_, 1);
  actions->addWidget(retrieve_);
  actions->addWidget(cancel_);
  actions->addWidget(close);
  layout->addLayout(actions);
  status_ = new QLabel(this);
  status_->setObjectName("pacsStatusLabel");
  status_->setTextFormat(Qt::PlainText);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  resize(900, 680);
}

void PacsDialog::loadServers() {
  serverCombo_->clear();
  servers_.clear();
  if (!QFileInfo::exists(serversPath_)) {
    status_->setText(QString("No servers file yet (%1): add a server with Edit Servers.").arg(serversPath_));
    return;
  }
  try {
    servers_ = pacs::readServersFile(serversPath_.toStdString());
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(e.what()));
    showError(this, "Servers File", QString::fromStdString(e.what()));
    return;
  }
  for (const pacs::Server& s : servers_) serverCombo_->addItem(QString::fromStdString(s.name));
  const int last = serverCombo_->findText(QSettings().value(kServerSetting).toString());
  if (last >= 0) serverCombo_->setCurrentIndex(last);
  status_->setText(QString("%1 servers from %2").arg(servers_.size()).arg(serversPath_));
}

void PacsDialog::editServers() {
  ServersEditor editor(serversPath_, this);
  if (editor.exec() == QDialog::Accepted) loadServers();
}

std::optional<pacs::Server> PacsDialog::currentServer() const {
  const int i = serverCombo_->currentIndex();
  if (i < 0 || i >= int(servers_.size())) return std::nullopt;
  return servers_[size_t(i)];
}

std::optional<QString> PacsDialog::askPassword(const pacs::Server& server, QWidget* parent, bool* asked) {
  bool declined = false;
  const std::string password = pacs::passwordFor(server, [&](const std::string& question) {
    if (asked) *asked = true;
    QInputDialog ask(parent);
    ask.setObjectName("pacsPasswordDialog");
    ask.setWindowTitle("PACS Password");
    ask.setLabelText(QString::fromStdString(question));
    ask.setTextEchoMode(QLineEdit::Password);
    declined = ask.exec() != QDialog::Accepted;
    return ask.textValue().toStdString();
  });
  if (declined) return std::nullopt;
  return QString::fromStdString(password);
}

std::optional<QString> PacsDialog::sessionPassword(const pacs::Server& server) {
  if (auto it = passwords_.find(server.name); it != passwords_.end()) return it->second;
  bool asked = false;
  auto password = askPassword(server, this, &asked);
  // Kept in memory while the dialog lives, so each search need not ask again; never written.
  if (password && asked) passwords_[server.name] = *password;
  return password;
}

void PacsDialog::setBusy(bool busy, const QString& status) {
  if (!busy && closeWhenIdle_) QMetaObject::invokeMethod(this, [this] { QDialog::done(QDialog::Rejected); }, Qt::QueuedConnection);
  search_->setEnabled(!busy);
  retrieve_->setEnabled(!busy);
  serverCombo_->setEnabled(!busy);
  cancel_->setEnabled(busy);
  if (!busy && progress_->maximum() == 0) progress_->setRange(0, 1);  // stop the busy indicator
  status_->setText(status);
}

void PacsDialog::fail(const QString& message) {
  plan_.reset();
  if (auto s = currentServer()) passwords_.erase(s->name);  // a refused password is asked again
  setBusy(false, "Error: " + message);
  showError(this, "PACS Error", message);
}

void PacsDialog::showError(QWidget* parent, const QString& title, const QString& message) {
  auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, parent);
  box->setObjectName("pacsErrorDialog");
  box->setTextFormat(Qt::PlainText);  // the message may quote the server
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void PacsDialog::search() {
  const auto server = currentServer();
  if (!server || worker_->busy()) return;
  QSettings().setValue(kServerSetting, QString::fromStdString(server->name));
  pacs::StudyQuery q;
  q.patientName = patientName_->text().trimmed().toStdString();
  q.patientId = patientId_->text().trimmed().toStdString();
  const QString from = dateFrom_->text().trimmed(), to = dateTo_->text().trimmed();
  if (!from.isEmpty() || !to.isEmpty()) q.date = (from == to ? from : from + "-" + to).toStdString();
  q.modality = modality_->text().trimmed().toStdString();
  q.accession = accession_->text().trimmed().toStdString();
  try {
    pacs::checkStudyQuery(q);
  } catch (const std::exception& e) {
    showError(this, "Search", QString::fromStdString(e.what()));
    return;
  }
  const auto password = sessionPassword(*server);
  if (!password) return;
  studies_->setRowCount(0);
  series_->setRowCount(0);
  setBusy(true, "Searching...");
  worker_->findStudies(*server, *password, q);
}

void PacsDialog::showStudies(const std::vector<pacs::StudyRecord>& studies) {
  studies_->setRowCount(int(studies.size()));
  for (int r = 0; r < int(studies.size()); ++r) {
    const pacs::StudyRecord& s = studies[size_t(r)];
    QStringList modalities;
    for (const std::string& m : s.modalities) modalities << QString::fromStdString(m);
    QTableWidgetItem* first = cell(s.patientName);
    first->setData(Qt::UserRole, QString::fromStdString(s.uid));
    first->setToolTip(QString::fromStdString(s.uid));  // tooltips are plain text unless they look like rich text
    studies_->setItem(r, 0, first);
    studies_->setItem(r, 1, cell(s.patientId));
    studies_->setItem(r, 2, cell(displayDate(s.date)));
    studies_->setItem(r, 3, cell(s.description));
    studies_->setItem(r, 4, cell(modalities.join(", ")));
    studies_->setItem(r, 5, count(s.series));
    studies_->setItem(r, 6, count(s.images));
  }
  studies_->resizeColumnsToContents();
  // One Study Instance UID under several patients (a mislabelled object, or a merge gone
  // wrong): the server lists the series of all of them under that study.
  std::map<std::string, std::set<std::string>> patientsOf;
  for (const pacs::StudyRecord& s : studies) patientsOf[s.uid].insert(s.patientId);
  QStringList shared;
  for (const auto& [uid, ids] : patientsOf) {
    if (ids.size() < 2) continue;
    QStringList names;
    for (const std::string& id : ids) names << untrustedText(id);
    shared << QString("study %1 under patients %2").arg(untrustedText(uid), names.join(", "));
  }
  studyWarning_->setText(shared.isEmpty() ? QString()
                                          : "The server lists one study under several patients (" + shared.join("; ") +
                                                "): its series may belong to either. Whatever opens is checked against "
                                                "the images' patient.");
  studyWarning_->setVisible(!shared.isEmpty());
  if (!studies.empty()) studies_->selectRow(0);
}

QString PacsDialog::selectedStudyUid() const {
  const auto rows = studies_->selectionModel()->selectedRows();
  if (rows.isEmpty()) return {};
  return studies_->item(rows.front().row(), 0)->data(Qt::UserRole).toString();
}

void PacsDialog::studySelected() {
  const QString study = selectedStudyUid();
  const auto server = currentServer();
  series_->setRowCount(0);
  if (study.isEmpty() || !server || worker_->busy()) return;
  const auto password = sessionPassword(*server);
  if (!password) return;
  setBusy(true, "Listing the study's series...");
  worker_->findSeries(*server, *password, study);
}

void PacsDialog::showSeries(const QString& studyUid, const std::vector<pacs::SeriesRecord>& series) {
  if (studyUid != selectedStudyUid()) return;  // the selection moved on meanwhile
  listed_ = series;
  series_->setRowCount(int(series.size()));
  for (int r = 0; r < int(series.size()); ++r) {
    const pacs::SeriesRecord& s = series[size_t(r)];
    // Reports and segmentations are listed and marked (greyed, their kind), not offered as volumes.
    const QString kind = objectKind(s.modality);
    QTableWidgetItem* first = count(s.number);
    first->setData(Qt::UserRole, QString::fromStdString(s.uid));
    first->setData(kKindRole, kind);
    first->setToolTip(QString::fromStdString(s.uid));
    series_->setItem(r, Number, first);
    series_->setItem(r, Modality, cell(s.modality));
    series_->setItem(r, Description, cell(s.description));
    series_->setItem(r, Images, count(s.images));
    series_->setItem(r, Kind, cell(kind.isEmpty() ? QString("images") : kindText(kind)));
    if (!kind.isEmpty())
      for (int c = Number; c <= Kind; ++c)
        if (QTableWidgetItem* item = series_->item(r, c)) {
          item->setForeground(QColor(140, 140, 140));
          if (c != Number) item->setToolTip(kindText(kind));
        }
  }
  markCached();
  series_->resizeColumnsToContents();
}

void PacsDialog::markCached() {
  const PacsCache cache(cacheRoot());
  const QString study = selectedStudyUid();
  for (int r = 0; r < series_->rowCount(); ++r) {
    bool cached = false;
    try {
      cached = cache.isComplete(study, series_->item(r, Number)->data(Qt::UserRole).toString());
    } catch (const std::invalid_argument&) {  // a UID that cannot name a folder: never cached
    }
    series_->setItem(r, Cache, cell(cached ? QString("complete") : QString()));
  }
}

QString PacsDialog::rowKind(int row) const { return series_->item(row, Number)->data(kKindRole).toString(); }

const pacs::SeriesRecord* PacsDialog::listed(const std::string& seriesUid) const {
  for (const pacs::SeriesRecord& s : listed_)
    if (s.uid == seriesUid) return &s;
  return nullptr;
}

QString PacsDialog::describe(const std::string& seriesUid) const {
  const pacs::SeriesRecord* s = listed(seriesUid);
  if (!s) return QString("series %1").arg(untrustedText(seriesUid));
  const QString kind = objectKind(s->modality);
  const QString what = kind == "report" ? "measurement report"
                       : kind == "segmentation" ? "segmentation"
                       : kind.isEmpty() ? "image series" : "series of objects";
  return QString("%1 '%2' (series %3)")
      .arg(what, untrustedText(s->description), s->number < 0 ? QString("?") : QString::number(s->number));
}

void PacsDialog::retrieve() {
  const QString study = selectedStudyUid();
  if (study.isEmpty() || !currentServer() || worker_->busy()) return;
  auto rows = series_->selectionModel()->selectedRows();
  if (rows.isEmpty()) {  // the whole study
    for (int r = 0; r < series_->rowCount(); ++r) rows << series_->model()->index(r, 0);
  }
  Plan plan{study, {}, {}};
  QStringList listedOnly;
  for (const QModelIndex& row : rows) {
    const std::string uid = series_->item(row.row(), Number)->data(Qt::UserRole).toString().toStdString();
    const QString kind = rowKind(row.row());
    if (kind.isEmpty()) plan.images.push_back(uid);
    else if (kind == "report" || kind == "segmentation") plan.objects.push_back(uid);
    else listedOnly << describe(uid);
  }
  if (plan.images.empty() && plan.objects.empty()) {
    status_->setText(listedOnly.isEmpty() ? QString("The study lists no series to retrieve")
                                          : "Listed, not opened here: " + listedOnly.join("; "));
    return;
  }
  // With its images, the study's reports and segmentations (small): those made on the
  // series that opens open with it.
  if (!plan.images.empty() && withObjects_->isChecked())
    for (int r = 0; r < series_->rowCount(); ++r) {
      const std::string uid = series_->item(r, Number)->data(Qt::UserRole).toString().toStdString();
      const QString kind = rowKind(r);
      if ((kind == "report" || kind == "segmentation") &&
          std::find(plan.objects.begin(), plan.objects.end(), uid) == plan.objects.end())
        plan.objects.push_back(uid);
    }
  plan_ = plan;
  fetch();
}

void PacsDialog::fetch() {
  const auto server = currentServer();
  if (!server || !plan_) return;
  const PacsCache cache(cacheRoot());
  std::vector<PacsWorker::Item> missing;
  try {
    for (const auto* list : {&plan_->images, &plan_->objects})
      for (const std::string& uid : *list)
        if (!cache.isComplete(plan_->study, QString::fromStdString(uid)))
          missing.push_back({plan_->study, QString::fromStdString(uid)});
  } catch (const std::exception& e) {
    plan_.reset();
    showError(this, "Retrieve", QString::fromStdString(e.what()));
    return;
  }
  if (missing.empty()) {  // everything complete in the cache: no network needed
    finish();
    return;
  }
  const auto password = sessionPassword(*server);
  if (!password) {
    plan_.reset();
    return;
  }
  progress_->setRange(0, 0);
  setBusy(true, QString("Retrieving %1 series into %2...").arg(missing.size()).arg(cache.studyFolder(plan_->study)));
  worker_->retrieve(*server, *password, cacheRoot(), missing);
}

void PacsDialog::finish() {
  const Plan plan = *plan_;
  const PacsCache cache(cacheRoot());
  std::vector<StudyObject> objects;
  try {
    for (const std::string& uid : plan.objects) {
      const pacs::SeriesRecord* s = listed(uid);
      for (StudyObject& o : readStudyObjects(s ? objectKind(s->modality) : QString(), cache.seriesFolder(plan.study, QString::fromStdString(uid)),
                                             describe(uid), plan.study.toStdString()))
        objects.push_back(std::move(o));
    }
  } catch (const std::exception& e) {
    plan_.reset();
    setBusy(false, "Error: " + untrustedText(e.what()));
    showError(this, "Open from PACS", untrustedText(e.what()));
    return;
  }
  if (plan.images.empty()) {
    // A report or segmentation alone: the image series it was made on comes with it.
    std::vector<std::string> images;
    for (const pacs::SeriesRecord& s : listed_)
      if (objectKind(s.modality).isEmpty()) images.push_back(s.uid);
    const StudyObject& first = objects.front();
    std::string madeOn;
    for (const std::string& uid : first.referencedSeries)
      if (std::find(images.begin(), images.end(), uid) != images.end()) madeOn = uid;
    if (madeOn.empty() && first.referencedSeries.empty() && images.size() == 1) madeOn = images.front();
    if (madeOn.empty()) {
      plan_.reset();
      const QString message =
          first.referencedSeries.empty()
              ? QString("The %1 names no image series, and the study has %2: select the image series to open it "
                        "with as well, then Retrieve and Open. Nothing was opened.")
                    .arg(first.description)
                    .arg(images.empty() ? QString("none") : QString("%1").arg(images.size()))
              : QString("The %1 was made on series %2, which the server does not list in this study: its images "
                        "are missing. Nothing was opened.")
                    .arg(first.description, untrustedText(first.referencedSeries.front()));
      setBusy(false, message);
      showError(this, "Open from PACS", message);
      return;
    }
    plan_->images = {madeOn};
    fetch();
    return;
  }
  plan_.reset();
  QString folder;
  try {
    folder = plan.images.size() == 1 ? cache.seriesFolder(plan.study, QString::fromStdString(plan.images.front()))
                                     : cache.studyFolder(plan.study);
  } catch (const std::exception& e) {
    showError(this, "Retrieve", QString::fromStdString(e.what()));
    return;
  }
  status_->setText("Opening " + folder);
  emit folderReady(folder, objects);
}

}  // namespace ui
