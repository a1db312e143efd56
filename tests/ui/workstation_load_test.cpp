// Loading, failure handling and export on the real window: a generated DICOM series opens
// through the background loader and becomes a recent folder; a broken folder shows the
// error dialog and leaves the open series alone; Cancel keeps it too; picks export as
// Slicer markups in LPS; the screenshot is the whole window.
#include <QApplication>
#include <QDropEvent>
#include <QMimeData>
#include <QMouseEvent>
#include <QUrl>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <QLabel>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <filesystem>

#include "io/series.h"
#include "phantom/dicom_writer.h"
#include "tests/ui/workstation_fixture.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"

namespace wstest {
namespace {

using LoadTest = WorkstationTest;

QMessageBox* errorDialog(ui::MainWindow& window) {
  for (QMessageBox* box : window.findChildren<QMessageBox*>())
    if (box->objectName() == "loadErrorDialog" && box->isVisible()) return box;
  return nullptr;
}

TEST_F(LoadTest, GeneratedSeriesOpensWithItsGeometryAndBecomesRecent) {
  openSphereSeries();
  ASSERT_NE(window->series(), nullptr);
  const core::Grid& g = window->series()->data.volume->grid;
  const core::Grid truth = sphereGrid();
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(g.dims[a], truth.dims[a]);
    EXPECT_NEAR(g.spacingMm[a], truth.spacingMm[a], 1e-6);
    EXPECT_NEAR(g.originLps[a], truth.originLps[a], 1e-3);
  }
  EXPECT_EQ(window->series()->label, sphereSeriesFolder());
  EXPECT_TRUE(QSettings().value("recentFolders").toStringList().contains(sphereSeriesFolder()));
  // The title names whose study it is (the phantom writer's patient), not where it came from.
  EXPECT_TRUE(window->windowTitle().contains("Phantom, Sightline (ID SIGHTLINE-PHANTOM)")) << window->windowTitle().toStdString();
}

// Opening a series draws the 3D view once, however many tools redraw it as they take the
// series (six full frames before the launch-to-first-image work of issue 24), and that frame
// is there when seriesOpened says so. The render window itself counts the frames.
TEST_F(LoadTest, OpeningDrawsThe3DViewOnceBeforeSeriesOpened) {
  vtkRenderWindow* dvrWindow = window->dvrView()->vtkWidget()->renderWindow();
  int frames = 0, framesWhenOpened = -1;
  vtkNew<vtkCallbackCommand> countFrame;
  countFrame->SetClientData(&frames);
  countFrame->SetCallback([](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  QObject scope;
  QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&] { framesWhenOpened = frames; });
  for (int opening = 0; opening < 2; ++opening) {  // a first study, then the same one again
    frames = 0;
    framesWhenOpened = -1;
    const unsigned long tag = dvrWindow->AddObserver(vtkCommand::EndEvent, countFrame);
    window->openDemo();  // synchronous: no paint event can add a frame in between
    dvrWindow->RemoveObserver(tag);
    EXPECT_EQ(framesWhenOpened, 1) << "opening " << opening + 1;
  }
  EXPECT_TRUE(window->dvrView()->volumeShown());
}

TEST_F(LoadTest, DroppingAFolderOpensIt) {
  bool opened = false;
  QObject::connect(window.get(), &ui::MainWindow::seriesOpened, [&opened] { opened = true; });
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(sphereSeriesFolder())});
  const QPoint at(window->width() / 2, window->height() / 2);
  QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &drop);
  ASSERT_TRUE(waitFor([&] { return opened; }, 60000)) << "the dropped folder did not open";
  EXPECT_EQ(window->series()->label, sphereSeriesFolder());
}

TEST_F(LoadTest, StatusBarShowsPositionIndexAndValueUnderTheCursor) {
  openSphereSeries();
  // The panes start with the crosshair at the volume centre, which is the sphere's centre.
  ui::MprView* axial = window->mprView(render::PatientPlane::Axial);
  QWidget* w = axial->vtkWidget();
  const QPoint centre(w->width() / 2, w->height() / 2);
  const core::Vec3 lps = axial->widgetToLps(centre);
  ASSERT_LT(core::norm(lps - kSphere.centreLps), 0.5 * kSphere.radiusMm);
  QMouseEvent move(QEvent::MouseMove, QPointF(centre), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(w, &move);
  const QString text = window->cursorStatusText();
  EXPECT_TRUE(text.contains("LPS")) << text.toStdString();
  EXPECT_TRUE(text.contains("ijk")) << text.toStdString();
  EXPECT_TRUE(text.contains("500 HU")) << text.toStdString();  // inside the 500 HU sphere
  // Leaving the pane leaves no stale position: the crosshair is not the cursor.
  QEvent leave(QEvent::Leave);
  QApplication::sendEvent(w, &leave);
  EXPECT_TRUE(window->cursorStatusText().isEmpty()) << window->cursorStatusText().toStdString();
}

TEST_F(LoadTest, BrokenFolderShowsTheErrorDialogAndKeepsTheOpenStudy) {
  openSphereSeries();
  const ui::OpenSeries* before = window->series();
  const QString title = window->windowTitle();
  QTemporaryDir broken;
  QFile junk(broken.path() + "/IM0001.dcm");
  ASSERT_TRUE(junk.open(QIODevice::WriteOnly));
  junk.write(QByteArray(128, '\0') + "DICM" + QByteArray("this is not a data set", 22));
  junk.close();

  bool failed = false;
  QObject::connect(window.get(), &ui::MainWindow::loadFailed, [&failed] { failed = true; });
  window->openFolder(broken.path());
  ASSERT_TRUE(waitFor([&] { return failed; }, 30000)) << "no failure reported";
  QMessageBox* box = errorDialog(*window);
  ASSERT_NE(box, nullptr) << "no error dialog";
  EXPECT_FALSE(box->text().isEmpty());
  EXPECT_TRUE(box->detailedText().contains(broken.path())) << box->detailedText().toStdString();
  window->saveScreenshot(QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts/load_error.png", nullptr);
  EXPECT_EQ(window->series(), before) << "the open study was replaced";
  EXPECT_EQ(window->windowTitle(), title);
  box->accept();

  // A folder that does not exist fails the same way, at once.
  failed = false;
  window->openFolder(broken.path() + "/missing");
  EXPECT_TRUE(failed);
  EXPECT_EQ(window->series(), before);
}

// What the loader had to assume stays visible while the series is open: a status-bar label
// counts the warnings and its tooltip lists each one as io/ reports it.
TEST_F(LoadTest, LoadWarningsStayInTheStatusBarUntilACleanStudyOpens) {
  QTemporaryDir scratch;
  const std::string dir = (scratch.path() + "/gap").toStdString();
  const phantom::SeriesTruth truth = phantom::writeSeries(sphereVoxels(), {}, dir);
  std::filesystem::remove(truth.files.at(truth.files.size() / 2).path);  // a missing slice
  const std::vector<std::string> expected = io::scanFolder(dir).at(0).warnings;
  ASSERT_FALSE(expected.empty()) << "the gap should have been warned about";

  bool opened = false;
  QObject scope;
  QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
  window->openFolder(QString::fromStdString(dir));
  ASSERT_TRUE(waitFor([&] { return opened; }, 60000)) << "the series with a gap did not open";
  QLabel* label = window->statusBar()->findChild<QLabel*>("loadWarnings");
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(label->isVisible());
  EXPECT_TRUE(label->text().startsWith(QString::number(expected.size()) + " load warning")) << label->text().toStdString();
  for (const std::string& w : expected)
    EXPECT_TRUE(label->toolTip().contains(QString::fromStdString(w))) << w << " not in " << label->toolTip().toStdString();
  window->saveScreenshot(QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts/load_warnings.png", nullptr);

  ASSERT_TRUE(io::scanFolder(sphereSeriesFolder().toStdString()).at(0).warnings.empty());
  openSphereSeries();
  EXPECT_FALSE(label->isVisible()) << "a clean study still shows " << label->text().toStdString();
}

TEST_F(LoadTest, CancelKeepsTheOpenStudy) {
  openSphereSeries();
  const ui::OpenSeries* before = window->series();
  bool cancelled = false, opened = false;
  QObject::connect(window.get(), &ui::MainWindow::loadCancelled, [&cancelled] { cancelled = true; });
  QObject::connect(window.get(), &ui::MainWindow::seriesOpened, [&opened] { opened = true; });
  window->openFolder(sphereSeriesFolder());
  QPushButton* cancel = nullptr;
  for (QPushButton* b : window->findChildren<QPushButton*>())
    if (b->text() == "Cancel") cancel = b;
  ASSERT_NE(cancel, nullptr);
  EXPECT_TRUE(cancel->isVisible()) << "no Cancel while loading";
  cancel->click();
  ASSERT_TRUE(waitFor([&] { return cancelled || opened; }, 30000));
  EXPECT_TRUE(cancelled) << "the load finished before Cancel took effect";
  EXPECT_EQ(window->series(), before);
  EXPECT_FALSE(window->loading());
}

TEST_F(LoadTest, PicksExportAsSlicerMarkupsInLps) {
  openSphereSeries();
  click(dvrCentre());
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
  const core::Vec3 first = window->lastPick()->result.positionLps;
  click(dvrCentre() + QPoint(25, 0));
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
  const core::Vec3 second = window->lastPick()->result.positionLps;

  QTemporaryDir dir;
  const QString path = dir.path() + "/picks.mrk.json";
  QString error;
  ASSERT_TRUE(window->exportPicks(path, &error)) << error.toStdString();
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
  EXPECT_TRUE(root["@schema"].toString().contains("markups-schema"));
  const QJsonObject node = root["markups"].toArray().at(0).toObject();
  EXPECT_EQ(node["type"].toString(), "Fiducial");
  EXPECT_EQ(node["coordinateSystem"].toString(), "LPS");
  const QJsonArray points = node["controlPoints"].toArray();
  ASSERT_EQ(points.size(), 2);
  const core::Vec3 expected[2] = {first, second};
  for (int i = 0; i < 2; ++i) {
    const QJsonArray p = points.at(i).toObject()["position"].toArray();
    ASSERT_EQ(p.size(), 3);
    for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(p.at(a).toDouble(), expected[i][a]);
  }
  EXPECT_FALSE(window->exportPicks(dir.path() + "/no/such/folder/p.mrk.json", &error));
  EXPECT_FALSE(error.isEmpty());
}

TEST_F(LoadTest, ScreenshotIsTheWholeWindow) {
  openSphereSeries();
  QTemporaryDir dir;
  const QString path = dir.path() + "/window.png";
  QString error;
  ASSERT_TRUE(window->saveScreenshot(path, &error)) << error.toStdString();
  const QImage image(path);
  ASSERT_FALSE(image.isNull());
  const double dpr = window->devicePixelRatioF();
  EXPECT_EQ(image.width(), qRound(window->width() * dpr));
  EXPECT_EQ(image.height(), qRound(window->height() * dpr));
  // The 3D pane rendered something: its centre (the sphere, white TF) is brighter than its corner.
  const QPoint origin = window->dvrView()->vtkWidget()->mapTo(window.get(), QPoint(0, 0));
  const QPoint centre = origin + dvrCentre();
  const int centreGrey = qGray(image.pixel(qRound(centre.x() * dpr), qRound(centre.y() * dpr)));
  const int cornerGrey = qGray(image.pixel(qRound((origin.x() + 3) * dpr), qRound((origin.y() + 3) * dpr)));
  EXPECT_GT(centreGrey, cornerGrey + 20);
}

// Every toolbar action stays on the bar in a 1100 px wide window: none hides behind the
// toolbar's overflow (») button, which Qt shows only when the bar does not fit.
TEST_F(LoadTest, ToolbarFitsA1100PixelWindow) {
  openSphereSeries();
  window->resize(1100, 800);
  QApplication::processEvents();
  auto* bar = window->findChild<QToolBar*>("mainToolBar");
  ASSERT_NE(bar, nullptr);
  auto* overflow = bar->findChild<QToolButton*>("qt_toolbar_ext_button");
  ASSERT_NE(overflow, nullptr);
  EXPECT_FALSE(overflow->isVisible()) << "toolbar needs " << bar->sizeHint().width() << " px";
  window->resize(700, 800);  // the control: a narrow window does overflow
  QApplication::processEvents();
  EXPECT_TRUE(overflow->isVisible());
  window->resize(1100, 800);
  QApplication::processEvents();
  window->saveScreenshot(QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts/toolbar_1100.png", nullptr);
}

}  // namespace
}  // namespace wstest
