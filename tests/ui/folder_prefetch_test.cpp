// The start-up prefetch (ui/loading/folder_prefetch, issue 24) in the real window, handed over
// as app/gui/main.cpp does: the volume it gives is bit-identical to the normal path's, the
// folder's files are opened as often as one normal open does (the kernel counts the opens,
// inotify), the Series dock gets its listing, only the scan is read ahead where the reader
// will be asked which series, Cancel cancels, a bad folder gives the error
// the normal path gives, another folder ignores it, and closing or dropping it while it reads
// stops its reading at once; on the CPU ray caster its shading normals start with the load.
// Truths: the normal path in the same binary, and the kernel.
#include <sys/inotify.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <cstring>
#include <filesystem>
#include <optional>

#include "io/series.h"
#include "phantom/dicom_writer.h"
#include "render/ray_cast_tables.h"
#include "tests/ui/study_series.h"
#include "tests/ui/workstation_fixture.h"
#include "ui/loading/folder_listing.h"
#include "ui/loading/folder_prefetch.h"
#include "ui/rendering/rendering_panel.h"
#include "ui/series/series_browser.h"

namespace {

using wstest::waitFor;

// How often files in one folder were opened, by any thread of this process (or any other):
// inotify's IN_OPEN events on the folder, the folder itself not counted.
class OpenCounter {
 public:
  explicit OpenCounter(const QString& folder) : fd_(::inotify_init1(IN_NONBLOCK)) {
    EXPECT_GE(::inotify_add_watch(fd_, folder.toLocal8Bit().constData(), IN_OPEN), 0) << std::strerror(errno);
  }
  ~OpenCounter() { ::close(fd_); }
  OpenCounter(const OpenCounter&) = delete;
  OpenCounter& operator=(const OpenCounter&) = delete;

  // All opens so far (since the last reset()).
  int count() {
    alignas(inotify_event) char buffer[64 * 1024];
    for (ssize_t n; (n = ::read(fd_, buffer, sizeof buffer)) > 0;) {
      for (char* p = buffer; p < buffer + n;) {
        const auto* e = reinterpret_cast<const inotify_event*>(p);
        if ((e->mask & IN_Q_OVERFLOW) != 0) ADD_FAILURE() << "inotify queue overflowed";
        if (e->len > 0 && (e->mask & IN_ISDIR) == 0) ++opens_;
        p += sizeof(inotify_event) + e->len;
      }
    }
    return opens_;
  }
  void reset() {
    count();
    opens_ = 0;
  }

 private:
  int fd_;
  int opens_ = 0;
};

int fileCount(const QString& folder) { return int(QDir(folder).entryList(QDir::Files).size()); }

void expectSameVolume(const io::Volume& a, const io::Volume& b) {
  ASSERT_EQ(a.type, b.type);
  EXPECT_EQ(a.grid.dims, b.grid.dims);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(a.grid.spacingMm[axis], b.grid.spacingMm[axis]);
    EXPECT_EQ(a.grid.originLps[axis], b.grid.originLps[axis]);
  }
  EXPECT_EQ(a.grid.direction, b.grid.direction);
  EXPECT_EQ(a.rescale.slope, b.rescale.slope);
  EXPECT_EQ(a.rescale.intercept, b.rescale.intercept);
  ASSERT_EQ(a.voxelCount(), b.voxelCount());
  const size_t bytes = size_t(a.voxelCount()) * (a.type == io::VoxelType::Int16 ? sizeof(int16_t) : sizeof(float));
  EXPECT_EQ(std::memcmp(a.data(), b.data(), bytes), 0) << "the voxels differ";
  EXPECT_EQ(a.seriesUid, b.seriesUid);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.modality, b.modality);
  EXPECT_EQ(a.identity.patientName, b.identity.patientName);
  EXPECT_EQ(a.identity.patientId, b.identity.patientId);
  EXPECT_EQ(a.identity.studyUid, b.identity.studyUid);
  EXPECT_EQ(a.identity.seriesNumber, b.identity.seriesNumber);
  EXPECT_EQ(a.identity.frameOfReferenceUid, b.identity.frameOfReferenceUid);
  EXPECT_EQ(a.sourceFile, b.sourceFile);
  EXPECT_EQ(a.sourceFiles, b.sourceFiles);
  EXPECT_EQ(a.warnings, b.warnings);
}

// A series slow to decode (JPEG 2000 lossless, noise-like voxels): its load lasts long enough
// to be cancelled or closed in the middle. Written once per test binary.
QString slowSeriesFolder() {
  static QTemporaryDir dir;
  static const QString folder = [] {
    phantom::Voxels v;
    v.grid.dims = {512, 512, 32};
    v.grid.spacingMm = {1, 1, 2};
    v.int16Voxels.resize(size_t(v.grid.voxelCount()));
    uint32_t state = 12345;
    for (int16_t& value : v.int16Voxels) {
      state = state * 1664525u + 1013904223u;
      value = int16_t((state >> 16) % 3000) - 1000;
    }
    phantom::SeriesOptions options;
    options.transferSyntax = phantom::TransferSyntax::Jpeg2000Lossless;
    options.seriesDescription = "Slow to decode";
    phantom::writeSeries(v, options, (dir.path() + "/slow").toStdString());
    return dir.path() + "/slow";
  }();
  return folder;
}

class PrefetchTest : public wstest::WorkstationTest {
 protected:
  // A window built as app/gui/main.cpp builds it: the prefetch started before it.
  void rebuildWindow(std::unique_ptr<ui::FolderPrefetch> prefetch, bool chooseAutomatically = false) {
    window.reset();
    window = std::make_unique<ui::MainWindow>();
    window->setFolderPrefetch(std::move(prefetch));
    window->setChooseSeriesAutomatically(chooseAutomatically);
    window->resize(1100, 760);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  }
  // openFolder and wait; "" when it opened, else what stopped it.
  QString open(const QString& folder) {
    QString outcome = "timed out";
    bool done = false;
    QObject scope;
    QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&] { outcome.clear(), done = true; });
    QObject::connect(window.get(), &ui::MainWindow::loadFailed, &scope,
                     [&](const QString& message, const QString& details) { outcome = message + "\n" + details, done = true; });
    QObject::connect(window.get(), &ui::MainWindow::loadCancelled, &scope, [&] { outcome = "cancelled", done = true; });
    window->openFolder(folder);
    waitFor([&] { return done; }, 120000);
    return outcome;
  }
  QPushButton* cancelButton() {
    for (QPushButton* b : window->findChildren<QPushButton*>())
      if (b->text() == "Cancel") return b;
    return nullptr;
  }
  void closeErrorDialogs() {
    for (QMessageBox* box : window->findChildren<QMessageBox*>())
      if (box->objectName() == "loadErrorDialog" && box->isVisible()) box->accept();
  }
};

TEST_F(PrefetchTest, GivesTheNormalPathsVolumeAndReadsTheFolderOnce) {
  const QString folder = wstest::sphereSeriesFolder();
  ASSERT_FALSE(folder.isEmpty());
  OpenCounter opens(folder);
  ASSERT_EQ(open(folder), "");
  const std::shared_ptr<const io::Volume> normal = window->series()->data.volume;
  const int normalOpens = opens.count();
  ASSERT_GE(normalOpens, fileCount(folder)) << "the normal path opens every file";

  QSettings().remove("recentFolders");
  opens.reset();
  rebuildWindow(std::make_unique<ui::FolderPrefetch>(folder, false));
  // Everything one open reads has been read before the window is asked to open the folder...
  ASSERT_TRUE(waitFor([&] { return opens.count() >= normalOpens; }, 60000))
      << "the prefetch read " << opens.count() << " of " << normalOpens << " file opens";
  ASSERT_EQ(open(folder), "");
  // ...and the window reads none of it again.
  EXPECT_EQ(opens.count(), normalOpens);
  expectSameVolume(*normal, *window->series()->data.volume);
  EXPECT_EQ(window->series()->label, folder);
  EXPECT_TRUE(QSettings().value("recentFolders").toStringList().contains(folder));
  EXPECT_FALSE(window->loading());
}

// Several series with the automatic choice (a scripted run): the prefetch loads the one the
// window picks, and the Series dock still lists every series.
// On the CPU ray caster its tables start with the prefetched load (asked once it is in
// whether the volume is shaded: the normals only then) and are what the first 3D frame takes.
TEST_F(PrefetchTest, RayCastTablesStartWithTheLoadAndTheFirstFrameTakesThem) {
  const QString folder = wstest::sphereSeriesFolder();
  ASSERT_FALSE(folder.isEmpty());
  ui::setRendererChoice(render::RendererChoice::Cpu);
  for (const bool shaded : {true, false}) {
    SCOPED_TRACE(shaded ? "shaded" : "not shaded");
    int asked = 0;
    auto prefetch = std::make_unique<ui::FolderPrefetch>(folder, false);
    prefetch->startRayCastTables([&asked, shaded](const io::Volume& v) {
      asked += v.voxelCount() > 0;
      return shaded;
    });
    rebuildWindow(std::move(prefetch));
    ASSERT_EQ(open(folder), "");
    ASSERT_EQ(window->series()->scene.renderer, picking::Renderer::Cpu);
    EXPECT_EQ(asked, 1) << "asked once, with the loaded volume";
    const auto& job = window->series()->data.rayCastTables;
    ASSERT_NE(job, nullptr);
    EXPECT_EQ(job->hasNormals(), shaded);
    EXPECT_FALSE(job->isFor(*render::rayCastVoxels(*window->series()->data.image), render::defaultRayCastThreads()))
        << "the first frame did not take the prefetch's tables";
  }
  ui::setRendererChoice(render::RendererChoice::Auto);  // the fixture's
}

TEST_F(PrefetchTest, ScriptedRunTakesTheChosenSeriesAndListsTheStudy) {
  QTemporaryDir tmp;
  const QString folder = tmp.path() + "/study";
  QDir().mkpath(folder);
  for (const char* which : {"A", "A2"}) {
    const QDir source(studytest::seriesFolder(which));
    for (const QString& name : source.entryList(QDir::Files))
      ASSERT_TRUE(QFile::copy(source.filePath(name), folder + "/" + which + "_" + name));
  }
  window->setChooseSeriesAutomatically(true);
  OpenCounter opens(folder);
  ASSERT_EQ(open(folder), "");
  const std::shared_ptr<const io::Volume> normal = window->series()->data.volume;
  const int normalOpens = opens.count();
  const int normalRows = window->seriesBrowser()->table()->rowCount();
  ASSERT_EQ(normalRows, 2);

  opens.reset();
  rebuildWindow(std::make_unique<ui::FolderPrefetch>(folder, true), true);
  ASSERT_TRUE(waitFor([&] { return opens.count() >= normalOpens; }, 60000));
  ASSERT_EQ(open(folder), "");
  EXPECT_EQ(opens.count(), normalOpens);
  expectSameVolume(*normal, *window->series()->data.volume);
  EXPECT_EQ(window->seriesBrowser()->table()->rowCount(), normalRows);
  EXPECT_TRUE(window->seriesBrowser()->isVisible());
}

// Several series and no automatic choice: the reader will be asked, so only the scan is read
// ahead. Truth: the opens of the listing alone (ui::listFolder), and the window's normal path.
TEST_F(PrefetchTest, WhereTheReaderIsAskedOnlyTheScanIsPrefetched) {
  QTemporaryDir tmp;
  const QString folder = tmp.path() + "/study";
  QDir().mkpath(folder);
  for (const char* which : {"A", "B"}) {
    const QDir source(studytest::seriesFolder(which));
    for (const QString& name : source.entryList(QDir::Files))
      ASSERT_TRUE(QFile::copy(source.filePath(name), folder + "/" + which + "_" + name));
  }
  OpenCounter opens(folder);
  const ui::StudyListing truth = ui::listFolder(QFileInfo(folder).absoluteFilePath().toStdString(), {}, [] { return false; });
  ASSERT_EQ(truth.series.size(), 2u);
  const int listingOpens = opens.count();
  opens.reset();
  ui::FolderPrefetch prefetch(folder, false);
  const std::optional<ui::StudyListing> listing = prefetch.takeListing({});
  ASSERT_TRUE(listing.has_value());
  ASSERT_EQ(listing->series.size(), truth.series.size());
  for (size_t i = 0; i < truth.series.size(); ++i) {
    EXPECT_EQ(listing->series[i].uid, truth.series[i].uid);
    EXPECT_EQ(listing->series[i].files, truth.series[i].files);
    EXPECT_EQ(listing->thumbnails[i].pixels, truth.thumbnails[i].pixels);
  }
  // It loaded nothing (returns once its thread is done), so it read what the listing reads.
  EXPECT_EQ(prefetch.takeVolume(listing->series[0].uid, {}), nullptr);
  EXPECT_EQ(opens.count(), listingOpens);
  EXPECT_FALSE(prefetch.takeListing({}).has_value()) << "the listing is given once";
}

TEST_F(PrefetchTest, CancelDuringThePrefetchedLoadCancels) {
  const QString folder = slowSeriesFolder();
  // Handed to the window already shown, so that the prefetch has no head start.
  window->setFolderPrefetch(std::make_unique<ui::FolderPrefetch>(folder, false));
  bool cancelled = false, opened = false;
  QObject scope;
  QObject::connect(window.get(), &ui::MainWindow::loadCancelled, &scope, [&] { cancelled = true; });
  QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&] { opened = true; });
  window->openFolder(folder);
  auto* bar = window->findChild<QProgressBar*>();
  ASSERT_NE(bar, nullptr);
  // The window's load job waits on the prefetch's load once the bar says "Loading".
  ASSERT_TRUE(waitFor([&] { return opened || bar->format().startsWith("Loading"); }, 60000));
  ASSERT_FALSE(opened) << "the prefetched load ended before it could be cancelled";
  ASSERT_NE(cancelButton(), nullptr);
  EXPECT_TRUE(cancelButton()->isVisible());
  cancelButton()->click();
  ASSERT_TRUE(waitFor([&] { return cancelled || opened; }, 60000));
  EXPECT_TRUE(cancelled) << "the load finished before Cancel took effect";
  EXPECT_EQ(window->series(), nullptr);
  EXPECT_FALSE(window->loading());
  // The cancelled prefetch offers nothing more: opening again reads the folder afresh.
  OpenCounter opens(folder);
  ASSERT_EQ(open(folder).toStdString(), "");
  EXPECT_GE(opens.count(), 2 * fileCount(folder)) << "not read again: scan and load open every file";
  const std::vector<io::SeriesInfo> scan = io::scanFolder(folder.toStdString());
  expectSameVolume(*io::loadSeries(scan.at(0)), *window->series()->data.volume);
}

TEST_F(PrefetchTest, ABadFolderGivesTheErrorTheNormalPathGives) {
  QTemporaryDir broken;
  QFile junk(broken.path() + "/IM0001.dcm");
  ASSERT_TRUE(junk.open(QIODevice::WriteOnly));
  junk.write(QByteArray(128, '\0') + "DICM" + QByteArray("this is not a data set", 22));
  junk.close();
  const QString normal = open(broken.path());
  ASSERT_FALSE(normal.isEmpty());
  ASSERT_NE(normal, "timed out");
  closeErrorDialogs();

  rebuildWindow(std::make_unique<ui::FolderPrefetch>(broken.path(), false));
  EXPECT_EQ(open(broken.path()), normal);
  bool dialog = false;
  for (QMessageBox* box : window->findChildren<QMessageBox*>())
    dialog = dialog || (box->objectName() == "loadErrorDialog" && box->isVisible());
  EXPECT_TRUE(dialog) << "no error dialog";
  closeErrorDialogs();

  // A folder that does not exist: the same message at once, prefetch or not.
  const QString missing = broken.path() + "/missing";
  const QString normalMissing = open(missing);
  closeErrorDialogs();
  rebuildWindow(std::make_unique<ui::FolderPrefetch>(missing, false));
  EXPECT_EQ(open(missing), normalMissing);
  closeErrorDialogs();
}

TEST_F(PrefetchTest, AnotherFolderIgnoresThePrefetch) {
  const QString prefetched = studytest::seriesFolder("A"), other = studytest::seriesFolder("B");
  rebuildWindow(std::make_unique<ui::FolderPrefetch>(prefetched, false));
  ASSERT_EQ(open(other), "");
  const std::vector<io::SeriesInfo> scan = io::scanFolder(QFileInfo(other).absoluteFilePath().toStdString());
  expectSameVolume(*io::loadSeries(scan.at(0)), *window->series()->data.volume);
  EXPECT_EQ(window->series()->data.volume->identity.patientId, "B-002");
  // Dropped, not kept for later: the prefetched folder opens afresh, reading its files again.
  OpenCounter opens(prefetched);
  ASSERT_EQ(open(prefetched), "");
  EXPECT_GE(opens.count(), 2 * fileCount(prefetched));
  EXPECT_EQ(window->series()->data.volume->identity.patientId, "A-001");
}

int threadCount() { return int(std::distance(std::filesystem::directory_iterator("/proc/self/task"), {})); }

// Started and dropped at once, and a window closed while its prefetch reads: the reading stops
// (no file of the folder is opened afterwards) and no thread is left behind.
TEST_F(PrefetchTest, DroppingOrClosingWhileItReadsStopsIt) {
  const QString folder = slowSeriesFolder();
  OpenCounter opens(folder);
  const int threadsBefore = threadCount();
  { ui::FolderPrefetch prefetch(folder, true); }
  EXPECT_EQ(threadCount(), threadsBefore);
  const int afterDrop = opens.count();
  QTest::qWait(300);
  EXPECT_EQ(opens.count(), afterDrop) << "files opened after the prefetch was dropped";

  window->setChooseSeriesAutomatically(true);
  window->setFolderPrefetch(std::make_unique<ui::FolderPrefetch>(folder, true));
  window->openFolder(folder);
  auto* bar = window->findChild<QProgressBar*>();
  ASSERT_TRUE(waitFor([&] { return bar->format().startsWith("Loading") && opens.count() > afterDrop + fileCount(folder); }, 60000));
  window.reset();  // closed in the middle of the prefetched load
  const int afterClose = opens.count();
  EXPECT_LT(afterClose - afterDrop, 2 * fileCount(folder)) << "the load ran to its end";
  QTest::qWait(300);
  EXPECT_EQ(opens.count(), afterClose) << "files opened after the window closed";
  window = std::make_unique<ui::MainWindow>();  // for TearDown
}

}  // namespace
