// The PACS GUI (File > Open from PACS, Export Picks as DICOM SR, Store Picks to PACS)
// against a real Orthanc (tests/pacs/orthanc_server.h) under Xvfb, over DICOMweb and DIMSE,
// driven through the dialogs' objectNames. Truths: the uploaded files' UIDs and attributes
// as DCMTK reads them, the phantom folders a retrieve came from (voxel-identical through
// io/), the pick as the window reports it (dsrdump's reading of the SR), dciodvfy, and a
// query after the store.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFile>
#include <QInputDialog>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>
#include <QTimer>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>

#include "pacs/client.h"
#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "tests/support/gui_app.h"
#include "tests/support/process_runner.h"
#include "ui/loading/open_series.h"
#include "ui/main_window.h"
#include "ui/measure/measure_tool.h"
#include "ui/pacs/pacs_cache.h"
#include "ui/pacs/pacs_dialog.h"
#include "ui/pacs/pacs_worker.h"
#include "ui/pacs/servers_editor.h"
#include "ui/views/dvr_view.h"

using pacstest::OrthancServer;
namespace fs = std::filesystem;

namespace {

// The small series every test queries and retrieves; the large one (160 images of 128 KiB)
// is retrieved while the test cancels it at image kCancelAt and counts timer ticks.
pacstest::WrittenSeries smallSeries() {
  phantom::SeriesOptions o;
  o.patientName = "Gui^Patient";
  o.patientId = "PAT-GUI";
  o.seriesDescription = "GUI phantom";
  return pacstest::phantomSeries("gui-64x64x20", {64, 64, 20}, o);
}
const int kCancelAt = 20;
pacstest::WrittenSeries largeSeries() { return pacstest::phantomSeries("interrupted-256x256x160", {256, 256, 160}, {}); }

// Runs the GUI thread's event loop as the application would (QTest::qWaitFor sleeps
// between its rounds, which would hide a blocked GUI thread) until condition holds.
bool waitFor(const std::function<bool()>& condition, int timeoutMs = 30000) {
  QElapsedTimer elapsed;
  elapsed.start();
  QTimer poll;  // wakes the loop to look at the condition again
  poll.start(2);
  while (!condition()) {
    if (elapsed.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);  // as the main loop would
  }
  return true;
}

template <class T>
T* child(QWidget* parent, const char* name) {
  T* w = parent->findChild<T*>(name);
  if (!w) ADD_FAILURE() << "no " << name;
  return w;
}

QMessageBox* errorDialog() {
  for (QWidget* w : QApplication::topLevelWidgets())
    if (w->objectName() == "pacsErrorDialog" && w->isVisible()) return static_cast<QMessageBox*>(w);
  return nullptr;
}

// Each test over one protocol, "web" (DICOMweb) or "dimse": PacsGui runs it over both,
// PacsGuiWeb over DICOMweb only (the dialog's own logic, or passwords, which DIMSE lacks).
class PacsGuiBase : public ::testing::Test {
 protected:
  virtual std::string protocol() const = 0;
  void SetUp() override {
    SIGHTLINE_REQUIRE_DISPLAY();
    if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
    small_ = smallSeries();
    large_ = largeSeries();
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(test->name());
    name = name.substr(0, name.find('/')) + "-" + protocol();
    server_ = std::make_unique<OrthancServer>(pacstest::scratchFolder("orthanc-gui-" + name),
                                              pacstest::seededStorage("gui", {small_, large_}));
    // The window's defaults (servers file in XDG config, cache in XDG cache), in scratch folders.
    const std::string home = pacstest::scratchFolder("gui-home-" + name);
    setenv("XDG_CONFIG_HOME", (home + "/config").c_str(), 1);
    setenv("XDG_CACHE_HOME", (home + "/cache").c_str(), 1);
    setenv(OrthancServer::kPasswordEnv, OrthancServer::kPassword, 1);
    fs::create_directories(home + "/config/sightline");
    server_->writeServersFile(home + "/config/sightline/servers.json");
    cache_ = QString::fromStdString(home + "/cache/sightline/pacs");
    window_ = std::make_unique<ui::MainWindow>();
    window_->setChooseSeriesAutomatically(true);
    window_->resize(1000, 700);
    window_->show();
  }
  void TearDown() override {
    window_.reset();
    for (QWidget* w : QApplication::topLevelWidgets()) w->deleteLater();
    QCoreApplication::processEvents();
  }

  // File > Open from PACS, the test's server chosen.
  ui::PacsDialog* openDialog() {
    QAction* action = window_->findChild<QAction*>("openFromPacsAction");
    if (!action) {
      ADD_FAILURE() << "no File > Open from PACS";
      return nullptr;
    }
    action->trigger();
    ui::PacsDialog* dialog = nullptr;  // the one just opened (closed ones may await deletion)
    for (auto* d : window_->findChildren<ui::PacsDialog*>("pacsDialog"))
      if (d->isVisible()) dialog = d;
    if (!dialog) return nullptr;
    auto* combo = child<QComboBox>(dialog, "serverCombo");
    if (combo->findText(QString::fromStdString(protocol())) >= 0) {
      combo->setCurrentIndex(combo->findText(QString::fromStdString(protocol())));
    }
    return dialog;
  }
  // Search with the fields as they are; waits for the study table (and its series).
  static void search(ui::PacsDialog* dialog) {
    child<QPushButton>(dialog, "searchButton")->click();
    ASSERT_TRUE(waitFor([&] { return !dialog->worker()->busy() && child<QPushButton>(dialog, "searchButton")->isEnabled(); }));
  }
  static int rowOf(QTableWidget* table, const std::string& uid) {
    for (int r = 0; r < table->rowCount(); ++r)
      if (table->item(r, 0)->data(Qt::UserRole).toString().toStdString() == uid) return r;
    return -1;
  }
  // Selects the study, waits for its series, selects the series.
  static void selectSeries(ui::PacsDialog* dialog, const pacstest::WrittenSeries& s) {
    auto* studies = child<QTableWidget>(dialog, "studyTable");
    const int row = rowOf(studies, s.studyUid);
    ASSERT_GE(row, 0) << "study not listed";
    auto* series = child<QTableWidget>(dialog, "seriesTable");
    studies->selectRow(row);
    ASSERT_TRUE(waitFor([&] { return !dialog->worker()->busy() && rowOf(series, s.seriesUid) >= 0; }));
    series->selectRow(rowOf(series, s.seriesUid));
  }
  QString seriesFolder(const pacstest::WrittenSeries& s) const {
    return ui::PacsCache(cache_).seriesFolder(QString::fromStdString(s.studyUid), QString::fromStdString(s.seriesUid));
  }
  bool opened() const { return window_->series() != nullptr && !window_->loading(); }

  pacstest::WrittenSeries small_, large_;
  std::unique_ptr<OrthancServer> server_;
  std::unique_ptr<ui::MainWindow> window_;
  QString cache_;
};

class PacsGui : public PacsGuiBase, public ::testing::WithParamInterface<std::string> {
 protected:
  std::string protocol() const override { return GetParam(); }
};
class PacsGuiWeb : public PacsGuiBase {
 protected:
  std::string protocol() const override { return "web"; }
};

TEST_P(PacsGui, QueryListsTheUploadedStudiesAndTheirSeries) {
  ui::PacsDialog* dialog = openDialog();
  ASSERT_TRUE(dialog);
  search(dialog);
  auto* studies = child<QTableWidget>(dialog, "studyTable");
  std::set<std::string> listed;
  for (int r = 0; r < studies->rowCount(); ++r) listed.insert(studies->item(r, 0)->data(Qt::UserRole).toString().toStdString());
  EXPECT_EQ(listed, (std::set<std::string>{small_.studyUid, large_.studyUid}));
  const int row = rowOf(studies, small_.studyUid);
  ASSERT_GE(row, 0);
  const std::string file = small_.files.front();
  EXPECT_EQ(studies->item(row, 0)->text().toStdString(), pacstest::attribute(file, core::tag::PatientName));
  EXPECT_EQ(studies->item(row, 1)->text().toStdString(), pacstest::attribute(file, core::tag::PatientID));
  EXPECT_EQ(studies->item(row, 6)->text().toInt(), int(small_.files.size()));

  selectSeries(dialog, small_);
  auto* series = child<QTableWidget>(dialog, "seriesTable");
  ASSERT_EQ(series->rowCount(), 1);
  EXPECT_EQ(series->item(0, 2)->text().toStdString(), pacstest::attribute(file, core::tag::SeriesDescription));
  EXPECT_EQ(series->item(0, 3)->text().toInt(), int(small_.files.size()));

  // For a person to look at (build/pacs-test-scratch/gui-dialog-*.png).
  dialog->grab().save(QString::fromStdString(pacstest::scratchFolder("gui-dialog-" + protocol()) + "/dialog.png"));

  // A wildcard name selects the one study.
  child<QLineEdit>(dialog, "patientNameEdit")->setText("Gui*");
  search(dialog);
  ASSERT_EQ(studies->rowCount(), 1);
  EXPECT_EQ(studies->item(0, 0)->data(Qt::UserRole).toString().toStdString(), small_.studyUid);
  EXPECT_EQ(errorDialog(), nullptr);
}

TEST_P(PacsGui, RetrieveOpensTheSeriesVoxelIdenticalThenTheCacheOpensItWithoutNetwork) {
  ui::PacsDialog* dialog = openDialog();
  ASSERT_TRUE(dialog);
  search(dialog);
  selectSeries(dialog, small_);
  QSignalSpy ready(dialog, &ui::PacsDialog::folderReady);
  child<QPushButton>(dialog, "retrieveButton")->click();
  ASSERT_TRUE(waitFor([&] { return ready.count() == 1 && opened(); })) << child<QLabel>(dialog, "pacsStatusLabel")->text().toStdString();
  EXPECT_EQ(ready.at(0).at(0).toString(), seriesFolder(small_));
  EXPECT_EQ(window_->series()->label, QFileInfo(seriesFolder(small_)).absoluteFilePath());
  EXPECT_TRUE(pacstest::voxelIdentical(*window_->series()->data.volume, *pacstest::loadOnlySeries(small_.folder)));
  EXPECT_EQ(pacstest::filesEndingWith(seriesFolder(small_).toStdString(), ".dcm"), int(small_.files.size()));

  // Again, with the server gone after the search: the cache is complete, no network needed.
  dialog = openDialog();
  ASSERT_TRUE(dialog);
  search(dialog);
  selectSeries(dialog, small_);
  EXPECT_EQ(child<QTableWidget>(dialog, "seriesTable")->item(0, 4)->text(), "complete");
  server_->stop();
  QSignalSpy opens(window_.get(), &ui::MainWindow::seriesOpened);
  child<QPushButton>(dialog, "retrieveButton")->click();
  ASSERT_TRUE(waitFor([&] { return opens.count() == 1 && opened(); }));
  EXPECT_EQ(errorDialog(), nullptr);
  EXPECT_TRUE(pacstest::voxelIdentical(*window_->series()->data.volume, *pacstest::loadOnlySeries(small_.folder)));
}

TEST_P(PacsGui, CancelLeavesAConsistentCacheAndNothingOpenedThenRetrieveCompletesIt) {
  ui::PacsDialog* dialog = openDialog();
  ASSERT_TRUE(dialog);
  search(dialog);
  selectSeries(dialog, large_);
  // The GUI thread keeps processing events while the worker retrieves: a timer ticks. Cancel
  // waits for a tick, so a loaded machine that queues all early progress events behind one
  // wake-up cannot cancel before the timer had its turn; a blocked GUI thread never ticks,
  // never cancels, and the wait below fails.
  int ticksWhileBusy = 0, maxProgress = 0;
  QTimer ticker;
  QObject::connect(&ticker, &QTimer::timeout, [&] { ticksWhileBusy += dialog->worker()->busy(); });
  ticker.start(1);
  auto* cancel = child<QPushButton>(dialog, "cancelRetrieveButton");
  QObject::connect(dialog->worker(), &ui::PacsWorker::progress, cancel, [&](int received, int) {
    maxProgress = std::max(maxProgress, received);
    if (received >= kCancelAt && ticksWhileBusy > 0 && cancel->isEnabled()) cancel->click();
  });
  QSignalSpy cancelled(dialog->worker(), &ui::PacsWorker::cancelled);
  QSignalSpy ready(dialog, &ui::PacsDialog::folderReady);
  child<QPushButton>(dialog, "retrieveButton")->click();
  ASSERT_TRUE(waitFor([&] { return cancelled.count() == 1; }));
  ticker.stop();
  EXPECT_GT(ticksWhileBusy, 0) << "the GUI thread was blocked during the retrieve";
  EXPECT_GE(maxProgress, kCancelAt);
  auto* bar = child<QProgressBar>(dialog, "retrieveProgress");  // images received / listed
  EXPECT_EQ(bar->maximum(), int(large_.files.size()));
  EXPECT_GE(bar->value(), kCancelAt);
  const std::string folder = seriesFolder(large_).toStdString();
  const int kept = pacstest::filesEndingWith(folder, ".dcm");
  EXPECT_EQ(pacstest::filesEndingWith(folder, ".partial"), 0);
  EXPECT_GE(kept, kCancelAt);
  EXPECT_LT(kept, int(large_.files.size()));
  EXPECT_FALSE(ui::PacsCache(cache_).isComplete(QString::fromStdString(large_.studyUid), QString::fromStdString(large_.seriesUid)));
  QCoreApplication::processEvents();
  EXPECT_EQ(ready.count(), 0);
  EXPECT_EQ(window_->series(), nullptr) << "a cancelled retrieve opened something";
  EXPECT_EQ(errorDialog(), nullptr);

  // Retrieve again: the rest arrives and the series opens, voxel-identical to its source.
  QObject::disconnect(dialog->worker(), &ui::PacsWorker::progress, cancel, nullptr);
  child<QPushButton>(dialog, "retrieveButton")->click();
  ASSERT_TRUE(waitFor([&] { return ready.count() == 1 && opened(); }, 60000));
  EXPECT_EQ(pacstest::filesEndingWith(folder, ".dcm"), int(large_.files.size()));
  EXPECT_TRUE(pacstest::voxelIdentical(*window_->series()->data.volume, *pacstest::loadOnlySeries(large_.folder)));
}

TEST_F(PacsGuiWeb, ClosingTheDialogDuringARetrieveCancelsItAndOpensNothing) {
  QPointer<ui::PacsDialog> dialog = openDialog();
  ASSERT_TRUE(dialog);
  search(dialog);
  selectSeries(dialog, large_);
  QObject::connect(dialog->worker(), &ui::PacsWorker::progress, dialog, [&](int received, int) {
    if (received >= kCancelAt && dialog->isVisible()) dialog->close();
  });
  child<QPushButton>(dialog, "retrieveButton")->click();
  ASSERT_TRUE(waitFor([&] { return dialog.isNull(); })) << "the dialog did not close";
  const std::string folder = seriesFolder(large_).toStdString();
  EXPECT_EQ(pacstest::filesEndingWith(folder, ".partial"), 0);
  EXPECT_LT(pacstest::filesEndingWith(folder, ".dcm"), int(large_.files.size()));
  EXPECT_FALSE(ui::PacsCache(cache_).isComplete(QString::fromStdString(large_.studyUid), QString::fromStdString(large_.seriesUid)));
  QCoreApplication::processEvents();
  EXPECT_EQ(window_->series(), nullptr);
  EXPECT_FALSE(window_->loading());
}

// Answers the next modal dialog named `name` (a QInputDialog) with `text`, from the event loop.
void answerDialog(const char* name, const QString& text, bool* answered) {
  QTimer::singleShot(20, [name, text, answered] {
    auto* ask = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
    if (!ask || ask->objectName() != name) return answerDialog(name, text, answered);  // not open yet
    ask->setTextValue(text);
    *answered = true;
    ask->accept();
  });
}

TEST_P(PacsGui, RefusalsShowTheErrorDialogWithThePacsErrorAndOpenNothing) {
  const std::string home = std::getenv("XDG_CONFIG_HOME");
  const std::string servers = home + "/sightline/servers.json";
  OrthancServer::Entries refused;
  const char* wrongPassword = "not-the-password";
  if (protocol() == "web") setenv(OrthancServer::kPasswordEnv, wrongPassword, 1);
  else refused.callingAet = "NOBODY";  // not in Orthanc's DicomModalities
  OrthancServer::Entries nobody;
  nobody.httpPort = nobody.dicomPort = pacstest::freePort();
  for (const auto& entries : {refused, nobody}) {
    server_->writeServersFile(servers, entries);
    ui::PacsDialog* dialog = openDialog();
    ASSERT_TRUE(dialog);
    search(dialog);
    QMessageBox* box = nullptr;
    ASSERT_TRUE(waitFor([&] { return (box = errorDialog()) != nullptr; }));
    const std::string text = box->text().toStdString();
    EXPECT_EQ(box->textFormat(), Qt::PlainText);
    EXPECT_FALSE(text.empty());
    EXPECT_EQ(text.find(wrongPassword), std::string::npos) << "the password must never be shown";
    EXPECT_EQ(text.find(OrthancServer::kPassword), std::string::npos);
    // The dialog shows the pacs/ client's own error, word for word.
    try {
      const pacs::Server s = pacs::findServer(pacs::readServersFile(servers), protocol());
      const char* env = std::getenv(OrthancServer::kPasswordEnv);
      pacs::makeClient(s, env ? env : "")->findStudies({});
      ADD_FAILURE() << "the client accepted what the dialog refused";
    } catch (const std::exception& e) {
      EXPECT_EQ(text, e.what());
    }
    EXPECT_EQ(child<QTableWidget>(dialog, "studyTable")->rowCount(), 0);
    box->close();
    dialog->close();
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  }
  EXPECT_EQ(window_->series(), nullptr);
}

TEST_F(PacsGuiWeb, PasswordIsAskedWhenItsVariableIsUnset) {
  unsetenv(OrthancServer::kPasswordEnv);
  ui::PacsDialog* dialog = openDialog();
  ASSERT_TRUE(dialog);
  bool answered = false;
  answerDialog("pacsPasswordDialog", OrthancServer::kPassword, &answered);
  search(dialog);
  EXPECT_TRUE(answered);
  EXPECT_EQ(errorDialog(), nullptr);
  EXPECT_GE(rowOf(child<QTableWidget>(dialog, "studyTable"), small_.studyUid), 0);
}

// dsrdump +Pl prints a point as (POINT,"frame of reference UID",x/y/z).
std::vector<std::array<double, 3>> pointsIn(const std::string& dump) {
  std::vector<std::array<double, 3>> out;
  const std::regex point(R"re(SCOORD3D:[^=]*=\(POINT,"[0-9.]*",([-0-9.e+]+)/([-0-9.e+]+)/([-0-9.e+]+)\))re");
  for (std::sregex_iterator it(dump.begin(), dump.end(), point), end; it != end; ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])});
  return out;
}

// dsrdump +Pl prints a polyline as (POLYLINE,"UID",x/y/z,x/y/z,...): its points.
std::vector<std::array<double, 3>> polylinesIn(const std::string& dump) {
  std::vector<std::array<double, 3>> out;
  const std::regex line(R"re(SCOORD3D:[^=]*=\(POLYLINE,"[0-9.]*",([^)]*)\))re");
  const std::regex point(R"re(([-0-9.e+]+)/([-0-9.e+]+)/([-0-9.e+]+))re");
  for (std::sregex_iterator it(dump.begin(), dump.end(), line), end; it != end; ++it) {
    const std::string list = (*it)[1];
    for (std::sregex_iterator p(list.begin(), list.end(), point); p != end; ++p)
      out.push_back({std::stod((*p)[1]), std::stod((*p)[2]), std::stod((*p)[3])});
  }
  return out;
}

TEST_P(PacsGui, PicksAndRulersExportAsValidSrThenStoreToPacsIsFoundByAQuery) {
  for (const char* tool : {"/usr/bin/dciodvfy", "/usr/bin/dsrdump"})
    if (::access(tool, X_OK) != 0) GTEST_SKIP() << tool << " is not installed (scripts/setup installs it)";
  // Retrieved from the PACS, as a clinician would have it, then a click in the 3D view.
  ui::PacsDialog* dialog = openDialog();
  ASSERT_TRUE(dialog);
  search(dialog);
  selectSeries(dialog, small_);
  child<QPushButton>(dialog, "retrieveButton")->click();
  ASSERT_TRUE(waitFor([&] { return opened(); }));
  QWidget* dvr = window_->dvrView();
  window_->clickDvr(QPointF(dvr->width() / 2.0, dvr->height() / 2.0));
  ASSERT_TRUE(window_->lastPick() && window_->lastPick()->result.hit) << window_->pickStatusText().toStdString();
  const core::Vec3 pick = window_->lastPick()->result.positionLps;
  // A ruler between two points placed through the measure tool (3 4 12 mm apart: 13 mm).
  const core::Vec3 rulerA{-10, -20, 110}, rulerB{-7, -16, 122};
  ui::MeasureTool* measure = window_->measureTool();
  measure->setKind(ui::MeasureTool::Kind::Ruler);
  measure->placePoint(rulerA);
  measure->placePoint(rulerB);
  measure->setKind(ui::MeasureTool::Kind::None);
  ASSERT_EQ(measure->measurements().lines.size(), 1u);

  const QString sr = QString::fromStdString(pacstest::scratchFolder("gui-sr-" + protocol())) + "/picks.dcm";
  QString error;
  ASSERT_TRUE(window_->exportPicks(sr, &error)) << error.toStdString();
  const auto v = testsupport::runProcess({"/usr/bin/dciodvfy", sr.toStdString()});
  EXPECT_TRUE(testsupport::linesStartingWith(v.err + v.out, "Error").empty()) << v.err << v.out;
  const auto d = testsupport::runProcess({"/usr/bin/dsrdump", "+Pl", "+Pu", sr.toStdString()});
  ASSERT_EQ(d.exitCode, 0) << d.err;
  const auto points = pointsIn(d.out);
  ASSERT_EQ(points.size(), 1u) << d.out;
  EXPECT_NEAR(points[0][0], pick.x, 0.01);
  EXPECT_NEAR(points[0][1], pick.y, 0.01);
  EXPECT_NEAR(points[0][2], pick.z, 0.01);
  EXPECT_NE(d.out.find("wysiwyp-centre"), std::string::npos) << "the method and position of the pick";
  const auto ruler = polylinesIn(d.out);
  ASSERT_EQ(ruler.size(), 2u) << d.out;
  const std::array<double, 3> a{rulerA.x, rulerA.y, rulerA.z}, b{rulerB.x, rulerB.y, rulerB.z};
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(ruler[0][c], a[c], 0.01);
    EXPECT_NEAR(ruler[1][c], b[c], 0.01);
  }
  std::smatch length;
  ASSERT_TRUE(std::regex_search(d.out, length, std::regex(R"re(Length"\)="([0-9.]+)" \(mm,UCUM)re"))) << d.out;
  EXPECT_NEAR(std::stod(length[1]), 13.0, 0.01) << "the ruler's length in mm";
  EXPECT_EQ(pacstest::attribute(sr.toStdString(), core::tag::StudyInstanceUID), small_.studyUid);

  // File > Store Picks to PACS, the test's server chosen; then a query finds the report.
  bool answered = false;
  answerDialog("storeServerDialog", QString::fromStdString(protocol()), &answered);
  window_->findChild<QAction*>("storePicksToPacsAction")->trigger();
  EXPECT_TRUE(answered);
  ASSERT_TRUE(waitFor([&] {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (w->objectName() == "pacsStoreResultDialog" && w->isVisible()) return true;
    return errorDialog() != nullptr;
  }));
  ASSERT_EQ(errorDialog(), nullptr) << errorDialog()->text().toStdString();
  const pacs::Server s = pacs::findServer(pacs::readServersFile(std::string(std::getenv("XDG_CONFIG_HOME")) +
                                                                "/sightline/servers.json"),
                                          protocol());
  int reports = 0;
  for (const pacs::SeriesRecord& r : pacs::makeClient(s, OrthancServer::kPassword)->findSeries(small_.studyUid))
    reports += r.modality == "SR";
  EXPECT_EQ(reports, 1) << "exactly the one report stored, nothing else";
}

// The servers editor writes the servers file's own form, which the dialog then uses.
TEST_P(PacsGui, ServersWrittenByTheEditorAreTheFileFormAndWork) {
  const QString path = QString::fromStdString(std::getenv("XDG_CONFIG_HOME")) + "/sightline/servers.json";
  QFile::remove(path);
  {
    ui::ServersEditor editor(path, window_.get());
    editor.show();
    child<QPushButton>(&editor, "addServerButton")->click();
    child<QLineEdit>(&editor, "serverNameEdit")->setText("hospital");
    if (protocol() == "web") {
      child<QLineEdit>(&editor, "dicomwebUrlEdit")->setText(QString::fromStdString(server_->dicomWebUrl()));
      child<QLineEdit>(&editor, "userEdit")->setText(OrthancServer::kUser);
      child<QLineEdit>(&editor, "passwordEnvEdit")->setText(OrthancServer::kPasswordEnv);
    } else {
      child<QComboBox>(&editor, "protocolCombo")->setCurrentText("DIMSE");
      child<QLineEdit>(&editor, "hostEdit")->setText("127.0.0.1");
      child<QSpinBox>(&editor, "portSpin")->setValue(server_->dicomPort());
      child<QLineEdit>(&editor, "calledAetEdit")->setText(OrthancServer::kAet);
      child<QLineEdit>(&editor, "callingAetEdit")->setText(OrthancServer::kCallingAet);
    }
    editor.grab().save(QString::fromStdString(pacstest::scratchFolder("gui-servers-" + protocol()) + "/editor.png"));
    child<QPushButton>(&editor, "addServerButton")->click();  // a second one, then removed again
    child<QPushButton>(&editor, "removeServerButton")->click();
    child<QPushButton>(&editor, "saveServersButton")->click();
    EXPECT_EQ(editor.result(), QDialog::Accepted);
  }
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QJsonArray list = QJsonDocument::fromJson(file.readAll()).object().value("servers").toArray();
  ASSERT_EQ(list.size(), 1);
  const QJsonObject o = list.at(0).toObject();
  EXPECT_EQ(o.value("name").toString(), "hospital");
  if (protocol() == "web") {
    EXPECT_EQ(o.keys(), (QStringList{"dicomweb", "name", "password-env", "user"}));
    EXPECT_EQ(o.value("password-env").toString(), OrthancServer::kPasswordEnv);
  } else {
    EXPECT_EQ(o.keys(), (QStringList{"dimse", "name"}));
    const QJsonObject d = o.value("dimse").toObject();
    EXPECT_EQ(d.keys(), (QStringList{"called-aet", "calling-aet", "host", "port"}));
    EXPECT_EQ(d.value("port").toInt(), server_->dicomPort());
  }
  file.seek(0);
  EXPECT_FALSE(file.readAll().contains(OrthancServer::kPassword)) << "never a password";

  ui::PacsDialog* dialog = openDialog();  // its combo holds "hospital" only
  ASSERT_TRUE(dialog);
  auto* combo = child<QComboBox>(dialog, "serverCombo");
  ASSERT_EQ(combo->count(), 1);
  EXPECT_EQ(combo->currentText(), "hospital");
  search(dialog);
  EXPECT_EQ(errorDialog(), nullptr);
  EXPECT_GE(rowOf(child<QTableWidget>(dialog, "studyTable"), small_.studyUid), 0);
}

INSTANTIATE_TEST_SUITE_P(Protocols, PacsGui, ::testing::Values("web", "dimse"));

}  // namespace
