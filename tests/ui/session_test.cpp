// Sessions and crash recovery in the real window (ui/main_window_session.cpp, ui/document/
// autosave.h): a session saved and opened in a new window shows the same picture and holds
// the same document bit for bit; the real `sightline --session` killed with SIGKILL leaves
// its autosave, and opening the study again offers it back; a session of another patient
// is refused. Truths: the first window's own pixels and state, and the files on disk.
#include <QAbstractButton>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <iostream>

#include <vtkCamera.h>

#include "tests/ui/measure_fixture.h"
#include "tests/ui/mpr_test_support.h"
#include "tests/ui/study_series.h"
#include "ui/document/autosave.h"
#include "ui/document/session_file.h"
#include "ui/document/study_document.h"

namespace {

using core::Vec3;
using ui::DocumentState;
using ui::MeasureTool;

const QString kSightline = QString(SIGHTLINE_BINARY_DIR) + "/app/sightline";

class SessionTest : public wstest::WorkstationTest {
 protected:
  void openAndWait(const std::function<void()>& start) {
    bool opened = false;
    QObject scope;
    QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
    start();
    ASSERT_TRUE(wstest::waitFor([&] { return opened; }, 60000)) << "opening timed out";
    QTest::qWait(50);
    window->renderAll();
    QApplication::processEvents();
  }
  void open(const std::string& which) {
    openAndWait([&] { window->openFolder(studytest::seriesFolder(which)); });
  }
  void newWindow() {
    window = std::make_unique<ui::MainWindow>();
    window->resize(1100, 760);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  }
  ui::MprView& axial() { return *window->mprView(render::PatientPlane::Axial); }
  Vec3 onAxial(int dx, int dy) {
    const QPoint c(axial().vtkWidget()->width() / 2, axial().vtkWidget()->height() / 2);
    return axial().widgetToLps(c + QPoint(dx, dy));
  }
  // A study read for a while: a pick, a ruler and an angle, a preset, a slab, W/L, a turned camera.
  void work() {
    window->setPreset("ct-bone");
    click(dvrCentre());
    ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
    MeasureTool& tool = *window->measureTool();
    tool.setKind(MeasureTool::Kind::Ruler);
    tool.placePoint(onAxial(-40, 0));
    tool.placePoint(onAxial(30, 10));
    tool.setKind(MeasureTool::Kind::Angle);
    tool.placePoint(onAxial(-20, -30));
    tool.placePoint(onAxial(0, 0));
    tool.placePoint(onAxial(25, -28));
    tool.setKind(MeasureTool::Kind::None);
    mprtest::sendKey(axial(), Qt::Key_BracketRight);
    mprtest::sendKey(axial(), Qt::Key_2);  // the bone window
    vtkCamera* camera = window->dvrView()->renderer()->GetActiveCamera();
    camera->Azimuth(35);
    camera->Elevation(-20);
    camera->OrthogonalizeViewUp();
    window->renderAll();
    QApplication::processEvents();
  }
  QImage panes() {
    window->renderAll();
    QApplication::processEvents();
    QTest::qWait(50);
    QApplication::processEvents();
    return window->centralWidget()->grab().toImage().convertToFormat(QImage::Format_RGB32);
  }
  QMessageBox* visibleBox(const QString& objectName) {
    for (QMessageBox* box : window->findChildren<QMessageBox*>())
      if (box->objectName() == objectName && box->isVisible()) return box;
    return nullptr;
  }
  QTemporaryDir tmp_;
};

// How many pixels differ, and by at most how much in any channel.
std::pair<int, int> difference(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return {a.width() * a.height(), 255};
  int count = 0, most = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      const int d = std::max({std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)), std::abs(qBlue(p) - qBlue(q))});
      if (d) ++count;
      most = std::max(most, d);
    }
  return {count, most};
}

TEST_F(SessionTest, ASavedSessionReopensInANewWindowAsTheSamePictureAndDocument) {
  open("A");
  work();
  const DocumentState saved = window->document()->state();
  const QImage before = panes();
  const QString path = tmp_.path() + "/reading.sightline.json";
  QString error;
  ASSERT_TRUE(window->saveSession(path, &error)) << error.toStdString();

  newWindow();
  openAndWait([&] { ASSERT_TRUE(window->openSession(path)); });
  EXPECT_TRUE(window->document()->state() == saved) << "the document bit for bit";
  EXPECT_EQ(window->document()->undoStack()->count(), 0) << "a session opened in a new window is its start";
  const QImage after = panes();
  before.save(QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts/session_before.png");
  after.save(QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts/session_after.png");
  const auto [count, most] = difference(before, after);
  std::cout << count << " of " << before.width() * before.height() << " pixels differ, by at most " << most << "\n";
  EXPECT_EQ(count, 0) << "most " << most;

  // And again through sightline --session --screenshot: the same document opens in the CLI's window.
  QProcess child;
  child.start(kSightline, {"--session", path, "--screenshot", tmp_.path() + "/s.png"});
  ASSERT_TRUE(child.waitForFinished(120000));
  EXPECT_EQ(child.exitCode(), 0) << child.readAllStandardError().toStdString();
  EXPECT_TRUE(QFile::exists(tmp_.path() + "/s.png"));
}

TEST_F(SessionTest, AKilledWorkstationLeavesItsWorkAndOpeningTheStudyOffersItBack) {
  open("A");
  work();
  const QString path = tmp_.path() + "/before-crash.sightline.json";
  ASSERT_TRUE(window->saveSession(path, nullptr));
  const ui::Session session = ui::readSessionFile(path.toStdString());
  window.reset();  // a clean exit: its autosaves are gone
  const QString autosave = ui::Autosave::pathFor(ui::documentKey(session.identity, {}));
  ASSERT_FALSE(QFile::exists(autosave));

  // The real workstation opens the session, writes its autosave, and is killed.
  QProcess child;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("XDG_CONFIG_HOME", tmp_.path() + "/config");  // its recent folders: not the user's
  child.setProcessEnvironment(env);
  child.start(kSightline, {"--session", path});
  ASSERT_TRUE(child.waitForStarted(10000));
  ASSERT_TRUE(wstest::waitFor([&] { return QFile::exists(autosave); }, 90000))
      << "no autosave appeared: " << child.readAllStandardError().toStdString();
  QTest::qWait(2 * ui::Autosave::kDelayMs);
  child.kill();  // SIGKILL: no clean exit
  ASSERT_TRUE(child.waitForFinished(10000));
  ASSERT_TRUE(QFile::exists(autosave)) << "a killed workstation keeps its autosave";
  EXPECT_TRUE(ui::readSessionFile(autosave.toStdString()).document == session.document);

  // Opening the same study offers it back; Restore restores exactly what was there.
  newWindow();
  open("A");
  QMessageBox* offer = visibleBox("restoreDialog");
  ASSERT_NE(offer, nullptr) << "opening the study offers its unsaved work";
  EXPECT_TRUE(offer->text().contains("ALPHA, ANNA (ID A-001)")) << offer->text().toStdString();
  EXPECT_TRUE(offer->text().contains("1 picks, 1 rulers, 1 angles")) << offer->text().toStdString();
  offer->findChild<QAbstractButton*>("restoreButton")->click();
  QApplication::processEvents();
  EXPECT_TRUE(window->document()->state() == session.document);
  EXPECT_EQ(window->measureTool()->count(), 2);

  // Discard: the file goes, and the next opening offers nothing.
  window.reset();
  ASSERT_TRUE(ui::readSessionFile(path.toStdString()).document == session.document);
  {
    QFile::copy(path, autosave);  // as if the workstation had been killed again
  }
  newWindow();
  open("A");
  offer = visibleBox("restoreDialog");
  ASSERT_NE(offer, nullptr);
  offer->findChild<QAbstractButton*>("discardButton")->click();
  QApplication::processEvents();
  EXPECT_FALSE(QFile::exists(autosave));
  EXPECT_TRUE(window->document()->state().empty() || window->document()->state().picks.empty());
}

TEST_F(SessionTest, ASessionOfAnotherPatientIsRefusedAndABadOneGivesAnError) {
  open("A");
  work();
  const QString path = tmp_.path() + "/a.sightline.json";
  ASSERT_TRUE(window->saveSession(path, nullptr));
  // The same series UID under another patient (a wrongly edited copy): refused, naming both.
  phantom::SeriesOptions other = studytest::seriesOf("CHARLIE^CAL", "C-003", studytest::kStudyA, studytest::kFrameA, "copy");
  other.seriesUid = studytest::kSeriesA;
  phantom::writeSeries(wstest::sphereVoxels(), other, (tmp_.path() + "/copy").toStdString());
  newWindow();
  openAndWait([&] { ASSERT_TRUE(window->openSession(path, tmp_.path() + "/copy")); });
  QMessageBox* box = visibleBox("sessionMismatchDialog");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains("ALPHA, ANNA (ID A-001)")) << box->text().toStdString();
  EXPECT_TRUE(box->text().contains("CHARLIE, CAL (ID C-003)")) << box->text().toStdString();
  EXPECT_TRUE(window->document()->state().picks.empty()) << "nothing of the session applied";
  EXPECT_EQ(window->measureTool()->count(), 0);

  // A folder without the session's series: the loader's error, nothing opened.
  QString failure;
  QObject scope;
  QObject::connect(window.get(), &ui::MainWindow::loadFailed, &scope, [&failure](const QString& m) { failure = m; });
  ASSERT_TRUE(window->openSession(path, studytest::seriesFolder("B")));
  ASSERT_TRUE(wstest::waitFor([&] { return !failure.isEmpty(); }, 60000));
  EXPECT_TRUE(failure.contains("is not in")) << failure.toStdString();

  // The command line: a missing or broken session file is one error line, exit 1, no picture.
  QFile broken(tmp_.path() + "/broken.json");
  ASSERT_TRUE(broken.open(QIODevice::WriteOnly));
  broken.write("{\"format\": \"sightline-session\", \"version\": 1, \"series\": 3}");
  broken.close();
  for (const QString& bad : {tmp_.path() + "/missing.json", tmp_.path() + "/broken.json"}) {
    QProcess child;
    child.start(kSightline, {"--session", bad, "--screenshot", tmp_.path() + "/x.png"});
    ASSERT_TRUE(child.waitForFinished(60000));
    EXPECT_EQ(child.exitCode(), 1);
    const QByteArray err = child.readAllStandardError();
    EXPECT_TRUE(err.startsWith("error: session")) << err.toStdString();
    EXPECT_EQ(err.count('\n'), 1) << err.toStdString();
    EXPECT_FALSE(QFile::exists(tmp_.path() + "/x.png"));
  }
}

}  // namespace
