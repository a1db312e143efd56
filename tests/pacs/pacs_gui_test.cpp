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
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QTimer>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>

#include "pacs/client.h"
#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "tests/support/gui_app.h"
#include "tests/support/process_runner.h"
#include "ui/dvr_view.h"
#include "ui/main_window.h"
#include "ui/open_series.h"
#include "ui/pacs_cache.h"
#include "ui/pacs_dialog.h"
#include "ui/pacs_worker.h"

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

class PacsGui : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    SIGHTLINE_REQUIRE_DISPLAY();
    if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
    small_ = smallSeries();
    large_ = largeSeries();
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(test->name());
    name = name.substr(0, name.find('/')) + "-" + GetParam();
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
    auto* dialog = window_->findChild<ui::PacsDialog*>("pacsDialog");
    if (!dialog) return nullptr;
    auto* combo = child<QComboBox>(dialog, "serverCombo");
    combo->setCurrentIndex(combo->findText(QString::fromStdString(GetParam())));
    EXPECT_EQ(combo->currentText().toStdString(), GetParam());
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
  // The GUI thread keeps processing events while the worker retrieves: a timer ticks.
  int ticksWhileBusy = 0, maxProgress = 0;
  QTimer ticker;
  QObject::connect(&ticker, &QTimer::timeout, [&] { ticksWhileBusy += dialog->worker()->busy(); });
  ticker.start(1);
  auto* cancel = child<QPushButton>(dialog, "cancelRetrieveButton");
  QObject::connect(dialog->worker(), &ui::PacsWorker::progress, cancel, [&](int received, int) {
    maxProgress = std::max(maxProgress, received);
    if (received >= kCancelAt && cancel->isEnabled()) cancel->click();
  });
  QSignalSpy cancelled(dialog->worker(), &ui::PacsWorker::cancelled);
  QSignalSpy ready(dialog, &ui::PacsDialog::folderReady);
  child<QPushButton>(dialog, "retrieveButton")->click();
  ASSERT_TRUE(waitFor([&] { return cancelled.count() == 1; }));
  ticker.stop();
  EXPECT_GT(ticksWhileBusy, 0) << "the GUI thread was blocked during the retrieve";
  EXPECT_GE(maxProgress, kCancelAt);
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

INSTANTIATE_TEST_SUITE_P(Protocols, PacsGui, ::testing::Values("web", "dimse"));

}  // namespace
