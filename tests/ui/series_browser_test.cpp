// The Series dock (ui/series/series_browser.h) in the real window, on a folder holding two
// series of one study and a measurement report about the first, all real DICOM written here:
// every series listed once with a preview, the report marked and not offered as a volume, a
// click switching series without a rescan (the document, preset and window/level stay), a
// double-click on the report opening its ruler. Truths: what was written into the folder.
#include <QDir>
#include <QFile>
#include <QHeaderView>
#include <QMessageBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "pacs/sr_writer.h"
#include "tests/ui/mpr_test_support.h"
#include "tests/ui/study_series.h"
#include "tests/ui/workstation_fixture.h"
#include "ui/document/study_document.h"
#include "ui/measure/measure_tool.h"
#include "ui/segment/segment_tool.h"
#include "ui/series/series_browser.h"
#include "ui/views/mpr_view.h"

namespace {

class SeriesBrowserTest : public wstest::WorkstationTest {
 protected:
  // A and A2 copied into one folder, with a report about A beside them.
  QString studyFolder() {
    const QString folder = tmp_.path() + "/study";
    QDir().mkpath(folder);
    for (const char* which : {"A", "A2"}) {
      const QDir source(studytest::seriesFolder(which));
      for (const QString& name : source.entryList(QDir::Files))
        EXPECT_TRUE(QFile::copy(source.filePath(name), folder + "/" + which + "_" + name));
    }
    const QDir a(studytest::seriesFolder("A"));
    const QString first = a.filePath(a.entryList(QDir::Files).front());
    pacs::writeMeasurementReport(first.toStdString(), {{}, {{{-10, -20, 35}, {14, -20, 35}}}},
                                 (folder + "/report.dcm").toStdString());
    return folder;
  }
  bool waitOpened(const std::function<void()>& start) {
    bool opened = false;
    QObject scope;
    QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
    start();
    return wstest::waitFor([&] { return opened; }, 60000);
  }
  QTableWidget& table() { return *window->seriesBrowser()->table(); }
  int rowOf(const QString& description) {
    for (int r = 0; r < table().rowCount(); ++r)
      if (table().item(r, 2)->text().startsWith(description)) return r;
    return -1;
  }
  QTemporaryDir tmp_;
};

TEST_F(SeriesBrowserTest, ListsTheStudySwitchesSeriesWithoutARescanAndOpensItsReport) {
  window->setChooseSeriesAutomatically(true);
  const QString folder = studyFolder();
  ASSERT_TRUE(waitOpened([&] { window->openFolder(folder); }));
  ASSERT_EQ(table().rowCount(), 3) << "two series and the report, each once";
  const int a = rowOf("A sphere"), a2 = rowOf("A second series"), report = rowOf("Sightline");
  ASSERT_GE(a, 0);
  ASSERT_GE(a2, 0);
  EXPECT_EQ(window->seriesBrowser()->kindAt(a), "volume");
  EXPECT_EQ(window->seriesBrowser()->kindAt(a2), "volume");
  ASSERT_GE(report, 0) << "the report is listed";
  EXPECT_EQ(window->seriesBrowser()->kindAt(report), "report");
  EXPECT_EQ(table().item(report, 3)->text(), "SR");
  EXPECT_EQ(table().item(a, 4)->text(), QString::number(wstest::sphereGrid().dims[2]));
  EXPECT_EQ(table().item(a2, 1)->text(), "2") << "the series number";
  EXPECT_FALSE(table().item(a, 0)->data(Qt::DecorationRole).value<QPixmap>().isNull()) << "a preview";
  EXPECT_TRUE(table().item(report, 0)->data(Qt::DecorationRole).value<QPixmap>().isNull());

  // Which series opened first does not matter; open A, choose a preset and a window.
  const QString openedFirst = QString::fromStdString(window->series()->data.volume->description);
  if (openedFirst != "A sphere") {
    ASSERT_TRUE(waitOpened([&] {
      QTest::mouseClick(table().viewport(), Qt::LeftButton, Qt::NoModifier, table().visualItemRect(table().item(a, 2)).center());
    }));
  }
  ASSERT_EQ(window->series()->data.volume->description, "A sphere");
  ui::StudyDocument* document = window->document();
  window->setPreset("ct-bone");
  mprtest::sendKey(*window->mprView(render::PatientPlane::Axial), Qt::Key_2);  // the bone window
  const render::WindowLevel wl = window->mprView(render::PatientPlane::Axial)->windowLevel();

  // A click on another volume's row: that series, loaded without scanning the folder again.
  ASSERT_TRUE(waitOpened([&] {
    QTest::mouseClick(table().viewport(), Qt::LeftButton, Qt::NoModifier, table().visualItemRect(table().item(a2, 2)).center());
  }));
  EXPECT_EQ(window->series()->data.volume->description, "A second series");
  EXPECT_EQ(table().rowCount(), 3);
  EXPECT_EQ(window->document(), document) << "the same study, the same document";
  EXPECT_EQ(window->series()->scene.tf.name, "ct-bone") << "the study's preset stays";
  const render::WindowLevel after = window->mprView(render::PatientPlane::Axial)->windowLevel();
  EXPECT_EQ(after.window, wl.window);
  EXPECT_EQ(after.level, wl.level);
  EXPECT_TRUE(table().item(a2, 2)->font().bold()) << "the open series is marked";

  // A click on the report row opens nothing as a volume; a double-click opens its ruler.
  const ui::OpenSeries* open = window->series();
  QTest::mouseClick(table().viewport(), Qt::LeftButton, Qt::NoModifier, table().visualItemRect(table().item(report, 2)).center());
  QTest::qWait(200);
  EXPECT_EQ(window->series(), open);
  ASSERT_TRUE(waitOpened([&] {
    QTest::mouseClick(table().viewport(), Qt::LeftButton, Qt::NoModifier, table().visualItemRect(table().item(a, 2)).center());
  }));
  // As a window system delivers a double-click: a press and release, then the double-click.
  const QPoint onReport = table().visualItemRect(table().item(report, 2)).center();
  QTest::mouseClick(table().viewport(), Qt::LeftButton, Qt::NoModifier, onReport);
  QTest::mouseDClick(table().viewport(), Qt::LeftButton, Qt::NoModifier, onReport);
  QApplication::processEvents();
  for (QMessageBox* box : window->findChildren<QMessageBox*>())
    ADD_FAILURE() << "dialog: " << box->text().toStdString();
  ASSERT_EQ(window->document()->state().lines.size(), 1u);
  EXPECT_EQ(window->document()->state().lines[0].pointsLps[0].x, -10.0);
  EXPECT_EQ(window->document()->state().lines[0].pointsLps[1].x, 14.0);
  saveArtifact("series_browser");
}

// A segmentation stored beside the images (as a retrieve from the PACS brings it back) is
// listed, marked, and opened into the study by a double-click.
TEST_F(SeriesBrowserTest, ASegmentationBesideTheImagesOpensByADoubleClick) {
  window->setChooseSeriesAutomatically(true);
  const QString folder = tmp_.path() + "/with-seg";
  QDir().mkpath(folder);
  const QDir a(studytest::seriesFolder("A"));
  for (const QString& name : a.entryList(QDir::Files)) ASSERT_TRUE(QFile::copy(a.filePath(name), folder + "/" + name));
  ASSERT_TRUE(waitOpened([&] { window->openFolder(folder); }));
  ui::SegmentTool& tool = *window->segmentTool();
  ASSERT_TRUE(tool.growAtSeed(wstest::kSphere.centreLps));
  ASSERT_TRUE(wstest::waitForSegmentEdit(*window));
  ASSERT_EQ(tool.count(), 1);
  QString error;
  ASSERT_TRUE(tool.exportSegment(0, folder + "/segmentation.dcm", &error)) << error.toStdString();
  const auto labelled = [](const segment::LabelMap& map) {
    int64_t n = 0;
    for (uint8_t v : map.voxels) n += v != 0;
    return n;
  };
  const int64_t voxels = labelled(tool.labelMap(0));
  ASSERT_GT(voxels, 0);
  ASSERT_TRUE(waitOpened([&] { window->openFolder(folder); }));  // the folder again: the SEG is beside
  int seg = -1;
  for (int r = 0; r < table().rowCount(); ++r)
    if (window->seriesBrowser()->kindAt(r) == "segmentation") seg = r;
  ASSERT_GE(seg, 0) << "the SEG is listed";
  EXPECT_EQ(table().item(seg, 3)->text(), "SEG");
  // The study's document still holds the grown segment, which the SEG would only repeat
  // (nothing is added twice): remove it, so the double-click brings it back.
  tool.remove(0);
  const int before = tool.count();
  const QPoint on = table().visualItemRect(table().item(seg, 2)).center();
  QTest::mouseClick(table().viewport(), Qt::LeftButton, Qt::NoModifier, on);
  QTest::mouseDClick(table().viewport(), Qt::LeftButton, Qt::NoModifier, on);
  QApplication::processEvents();
  ASSERT_EQ(tool.count(), before + 1) << "the SEG opened as a segment";
  EXPECT_EQ(labelled(tool.labelMap(before)), voxels) << "voxel for voxel";
}

}  // namespace
