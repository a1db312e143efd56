// A study's reports and segmentations through the PACS (issues 21 and 22): the sphere study
// of tests/ui/study_series.h (written by the phantom generator, GDCM) on a real Orthanc the
// test starts (tests/pacs/orthanc_server.h), over DICOMweb and DIMSE. In one window a
// segment is grown by a click in the 3D view (segment mode) and a ruler placed; File > Store
// Segment to PACS and Store Picks to PACS send them. In fresh windows File > Open from PACS
// lists the SR and SEG series marked as objects, and opens them with the study's images.
// Truths: the grown segment's voxel set before it was stored, the stored SEG read back by
// DCMTK's dcmseg (segment::readSegmentation), the placed ruler's ends as float32 (the SR's FL
// values), the server's own series list, and the patients of the two studies.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QTimer>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <cstdlib>
#include <iomanip>
#include <filesystem>

#include "pacs/client.h"
#include "segment/seg_dicom.h"
#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "tests/ui/study_series.h"
#include "ui/measure/measure_tool.h"
#include "ui/pacs/pacs_cache.h"
#include "ui/pacs/pacs_dialog.h"
#include "ui/pacs/pacs_worker.h"
#include "ui/segment/segment_tool.h"

using pacstest::OrthancServer;
namespace fs = std::filesystem;

namespace {

template <class T>
T* child(QWidget* parent, const char* name) {
  T* w = parent->findChild<T*>(name);
  if (!w) ADD_FAILURE() << "no " << name;
  return w;
}

int rowOf(QTableWidget* table, const std::string& uid) {
  for (int r = 0; r < table->rowCount(); ++r)
    if (table->item(r, 0)->data(Qt::UserRole).toString().toStdString() == uid) return r;
  return -1;
}

// Answers the next modal QInputDialog named `name` with `text`, from the event loop.
void answerDialog(const char* name, const QString& text, bool* answered) {
  QTimer::singleShot(20, [name, text, answered] {
    auto* ask = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
    if (!ask || ask->objectName() != name) return answerDialog(name, text, answered);
    ask->setTextValue(text);
    *answered = true;
    ask->accept();
  });
}

QMessageBox* visibleBox(const QString& objectName) {
  for (QWidget* w : QApplication::topLevelWidgets())
    if (w->objectName() == objectName && w->isVisible()) return qobject_cast<QMessageBox*>(w);
  return nullptr;
}

std::vector<std::string> filesOf(const QString& folder) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(folder.toStdString())) out.push_back(e.path().string());
  return out;
}

// The voxel indices a label map holds, in order: the exact set.
std::vector<int64_t> voxelSet(const segment::LabelMap& map) {
  std::vector<int64_t> out;
  for (size_t n = 0; n < map.voxels.size(); ++n)
    if (map.voxels[n] != 0) out.push_back(int64_t(n));
  return out;
}

// The segment's ends as the SR stores them (FL, float32), back in double.
double toFloat(double v) {
  volatile float f = static_cast<float>(v);  // volatile: GCC 12 at -O3 dropped a plain double(float(v)) here
  return f;
}
core::Vec3 asFloat(const core::Vec3& p) { return {toFloat(p.x), toFloat(p.y), toFloat(p.z)}; }

class PacsObjectsGui : public wstest::WorkstationTest, public ::testing::WithParamInterface<std::string> {
 protected:
  void SetUp() override {
    if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
    const std::string name = "objects-" + GetParam();
    server_ = std::make_unique<OrthancServer>(pacstest::scratchFolder("orthanc-" + name));
    pacstest::ensureQtApplication();
    server_->upload(filesOf(studytest::seriesFolder("A")));
    server_->upload(filesOf(studytest::seriesFolder("B")));
    // The window's defaults (servers file, cache, autosave) in scratch folders, before it is made.
    const std::string home = pacstest::scratchFolder("gui-home-" + name);
    setenv("XDG_CONFIG_HOME", (home + "/config").c_str(), 1);
    setenv("XDG_CACHE_HOME", (home + "/cache").c_str(), 1);
    setenv("XDG_STATE_HOME", (home + "/state").c_str(), 1);
    setenv(OrthancServer::kPasswordEnv, OrthancServer::kPassword, 1);
    fs::create_directories(home + "/config/sightline");
    fs::create_directories(home + "/cache");  // Mesa's shader cache goes there too
    server_->writeServersFile(home + "/config/sightline/servers.json");
    cache_ = QString::fromStdString(home + "/cache/sightline/pacs");
    artifacts_ = QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts";
    QDir().mkpath(artifacts_);
    WorkstationTest::SetUp();
    window->setChooseSeriesAutomatically(true);
  }
  void TearDown() override {
    WorkstationTest::TearDown();
    for (QWidget* w : QApplication::topLevelWidgets()) w->deleteLater();
    QCoreApplication::processEvents();
  }

  // A fresh window: a new document, nothing of the last one (its autosave goes with it).
  void freshWindow() {
    window.reset();
    QCoreApplication::processEvents();
    window = std::make_unique<ui::MainWindow>();
    window->setChooseSeriesAutomatically(true);
    window->resize(1100, 760);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  }

  void openLocal(const std::string& which) {
    bool opened = false;
    QObject scope;
    QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
    window->openFolder(studytest::seriesFolder(which));
    ASSERT_TRUE(wstest::waitFor([&] { return opened; }, 60000)) << "loading " << which << " timed out";
    // Faint, visible from -600 HU: the grow takes the sphere to its 50 % edge (segment_gui_test).
    picking::TransferFunction tf = wstest::faintTf();
    tf.scalarOpacity.points = {{-1000, 0.0}, {-600, 0.0}, {-400, 0.01}, {3000, 0.01}};
    window->setTransferFunction(tf);
    window->renderAll();
    QApplication::processEvents();
  }

  // File > Store ... to PACS through its action, the test's server chosen; waits for the result.
  void store(const char* action) {
    bool answered = false;
    answerDialog("storeServerDialog", QString::fromStdString(GetParam()), &answered);
    window->findChild<QAction*>(action)->trigger();
    ASSERT_TRUE(answered) << action;
    ASSERT_TRUE(wstest::waitFor([&] { return visibleBox("pacsStoreResultDialog") || visibleBox("pacsErrorDialog"); }, 30000));
    ASSERT_EQ(visibleBox("pacsErrorDialog"), nullptr) << visibleBox("pacsErrorDialog")->text().toStdString();
    visibleBox("pacsStoreResultDialog")->close();
    QApplication::processEvents();
  }

  // File > Open from PACS, the test's server, searched, the study selected and its series listed.
  ui::PacsDialog* dialogOnStudy(const std::string& studyUid) {
    window->findChild<QAction*>("openFromPacsAction")->trigger();
    ui::PacsDialog* dialog = nullptr;
    for (auto* d : window->findChildren<ui::PacsDialog*>("pacsDialog"))
      if (d->isVisible()) dialog = d;
    if (!dialog) {
      ADD_FAILURE() << "no PACS dialog";
      return nullptr;
    }
    auto* combo = child<QComboBox>(dialog, "serverCombo");
    combo->setCurrentIndex(combo->findText(QString::fromStdString(GetParam())));
    child<QPushButton>(dialog, "searchButton")->click();
    auto* studies = child<QTableWidget>(dialog, "studyTable");
    EXPECT_TRUE(wstest::waitFor([&] { return !dialog->worker()->busy() && rowOf(studies, studyUid) >= 0; }, 30000));
    studies->selectRow(rowOf(studies, studyUid));
    auto* series = child<QTableWidget>(dialog, "seriesTable");
    EXPECT_TRUE(wstest::waitFor([&] { return !dialog->worker()->busy() && series->rowCount() > 0; }, 30000));
    return dialog;
  }

  pacs::Server server() const {
    return pacs::findServer(pacs::readServersFile(std::string(std::getenv("XDG_CONFIG_HOME")) + "/sightline/servers.json"),
                            GetParam());
  }
  // The server's series of a study with this modality (its own list: the truth the dialog shows).
  std::vector<std::string> seriesOfModality(const std::string& study, const std::string& modality) const {
    std::vector<std::string> out;
    for (const pacs::SeriesRecord& r : pacs::makeClient(server(), OrthancServer::kPassword)->findSeries(study))
      if (r.modality == modality) out.push_back(r.uid);
    return out;
  }
  bool opened() const { return window->series() != nullptr && !window->loading(); }
  ui::SegmentTool& segments() { return *window->segmentTool(); }

  // Grows the sphere by a click in the 3D view, places a ruler, stores both to the PACS;
  // returns the segment's voxel set and the ruler's ends.
  void makeAndStore(std::vector<int64_t>* voxels, core::Grid* grid, std::array<core::Vec3, 2>* ruler) {
    openLocal("A");
    segments().growAction()->trigger();  // as G does
    click(dvrCentre());
    ASSERT_TRUE(wstest::waitForSegmentEdit(*window));
    ASSERT_EQ(segments().count(), 1) << window->statusBar()->currentMessage().toStdString();
    const segment::LabelMap grown = segments().labelMap(0);
    *voxels = voxelSet(grown);
    *grid = grown.grid;
    // The analytic ball (radius 30 mm, 1.5 x 1.5 x 2 mm voxels) within 3 %: the grow took the sphere.
    const double ballVoxels = 4.0 / 3.0 * 3.14159265358979 * 30 * 30 * 30 / (1.5 * 1.5 * 2.0);
    EXPECT_NEAR(double(voxels->size()), ballVoxels, 0.03 * ballVoxels);
    segments().growAction()->trigger();  // segment mode off again
    // A ruler through the measure tool, ends off the float32 grid so the SR's precision shows.
    *ruler = {core::Vec3{10.123456789, -21.987654321, 33.3333333}, core::Vec3{-4.4444444, -8.1234567, 51.7654321}};
    ui::MeasureTool* measure = window->measureTool();
    measure->setKind(ui::MeasureTool::Kind::Ruler);
    measure->placePoint((*ruler)[0]);
    measure->placePoint((*ruler)[1]);
    measure->setKind(ui::MeasureTool::Kind::None);
    ASSERT_EQ(measure->measurements().lines.size(), 1u);
    store("storeSegmentToPacsAction");
    store("storePicksToPacsAction");
    EXPECT_EQ(seriesOfModality(studytest::kStudyA, "SEG").size(), 1u);
    EXPECT_EQ(seriesOfModality(studytest::kStudyA, "SR").size(), 1u);
  }

  std::unique_ptr<OrthancServer> server_;
  QString cache_, artifacts_;
};

// The segment and the ruler come back with the study's images: listed and marked in the
// dialog, opened into the fresh window's document exactly.
TEST_P(PacsObjectsGui, StoredSegAndSrAreListedMarkedAndOpenWithTheStudysImages) {
  std::vector<int64_t> grown;
  core::Grid grid;
  std::array<core::Vec3, 2> ruler;
  ASSERT_NO_FATAL_FAILURE(makeAndStore(&grown, &grid, &ruler));
  const std::string seg = seriesOfModality(studytest::kStudyA, "SEG").front();
  const std::string sr = seriesOfModality(studytest::kStudyA, "SR").front();

  freshWindow();
  ASSERT_EQ(segments().count(), 0);
  ui::PacsDialog* dialog = dialogOnStudy(studytest::kStudyA);
  ASSERT_TRUE(dialog);
  auto* table = child<QTableWidget>(dialog, "seriesTable");
  ASSERT_EQ(table->rowCount(), 3) << "the image series, the SEG and the SR";
  const int kindColumn = 5;
  const int images = rowOf(table, studytest::kSeriesA), segRow = rowOf(table, seg), srRow = rowOf(table, sr);
  ASSERT_GE(images, 0);
  ASSERT_GE(segRow, 0);
  ASSERT_GE(srRow, 0);
  EXPECT_EQ(table->item(images, kindColumn)->text(), "images");
  EXPECT_TRUE(table->item(segRow, kindColumn)->text().startsWith("segmentation")) << table->item(segRow, kindColumn)->text().toStdString();
  EXPECT_TRUE(table->item(srRow, kindColumn)->text().startsWith("measurement report"));
  EXPECT_NE(table->item(segRow, 2)->foreground().color(), table->item(images, 2)->foreground().color()) << "marked (greyed)";
  dialog->grab().save(artifacts_ + "/pacs_objects_listed_" + QString::fromStdString(GetParam()) + ".png");

  // The image series, Retrieve and Open: the SEG and the SR come and open with it.
  ASSERT_TRUE(child<QCheckBox>(dialog, "openObjectsCheck")->isChecked());
  table->selectRow(images);
  child<QPushButton>(dialog, "retrieveButton")->click();
  ASSERT_TRUE(wstest::waitFor([&] { return opened() && segments().count() == 1 && window->measureTool()->measurements().lines.size() == 1; }, 60000))
      << child<QLabel>(dialog, "pacsStatusLabel")->text().toStdString() << " / "
      << window->statusBar()->currentMessage().toStdString();
  EXPECT_EQ(window->series()->data.volume->seriesUid, studytest::kSeriesA);
  EXPECT_EQ(visibleBox("segmentationMismatchDialog"), nullptr);
  EXPECT_EQ(visibleBox("reportRefusedDialog"), nullptr);

  // The segment equals the grown one and the stored SEG as dcmseg reads it: count and voxel set.
  const segment::LabelMap opened = segments().labelMap(0);
  ASSERT_EQ(opened.grid.dims, grid.dims);
  EXPECT_EQ(voxelSet(opened).size(), grown.size());
  EXPECT_EQ(voxelSet(opened), grown);
  const QString segFolder = ui::PacsCache(cache_).seriesFolder(QString::fromStdString(studytest::kStudyA), QString::fromStdString(seg));
  const std::vector<std::string> segFiles = filesOf(segFolder);
  ASSERT_EQ(segFiles.size(), 1u);
  EXPECT_EQ(voxelSet(segment::readSegmentation(segFiles.front(), grid)), grown);
  // The ruler's ends are the placed ones as the SR's FL (float32) holds them.
  const markups::Line& line = window->measureTool()->measurements().lines.front();
  for (size_t i = 0; i < 2; ++i) {
    const core::Vec3 want = asFloat(ruler[i]), got = line.pointsLps[i];
    EXPECT_EQ(got.x, want.x) << std::setprecision(17) << got.x << " placed " << ruler[i].x;
    EXPECT_EQ(got.y, want.y) << std::setprecision(17) << got.y << " placed " << ruler[i].y;
    EXPECT_EQ(got.z, want.z) << std::setprecision(17) << got.z << " placed " << ruler[i].z;
    EXPECT_NEAR(got.x, ruler[i].x, 1e-5);
  }
  saveArtifact("pacs_objects_opened_" + QString::fromStdString(GetParam()));
}

// A segmentation retrieved alone (a double-click on its row) brings the image series it was
// made on; copies that claim another patient, or name a series of the study in another Frame
// of Reference, are refused naming both; one made on a series the server does not hold says
// what is missing and opens nothing.
TEST_P(PacsObjectsGui, ASegAloneOpensItsSeriesAndAnotherPatientFrameOrAMissingSeriesIsRefused) {
  std::vector<int64_t> grown;
  core::Grid grid;
  std::array<core::Vec3, 2> ruler;
  ASSERT_NO_FATAL_FAILURE(makeAndStore(&grown, &grid, &ruler));
  const std::string seg = seriesOfModality(studytest::kStudyA, "SEG").front();
  // A's second series, in another Frame of Reference, joins the study on the server.
  const std::vector<std::string> a2 = filesOf(studytest::seriesFolder("A2"));
  server_->upload(a2);
  const std::string seriesA2 = pacstest::attribute(a2.front(), core::tag::SeriesInstanceUID);
  const std::string frameA2 = pacstest::attribute(a2.front(), core::tag::FrameOfReferenceUID);

  // Copies of that SEG written with DCMTK, each a series of its own: relabelled as patient B
  // (same study, same referenced series); in B's study naming a series the server does not
  // have; naming A2 as the series it was made on, its Frame of Reference still A's.
  QString error;
  const std::string dir = pacstest::scratchFolder("objects-relabelled-" + GetParam());
  ASSERT_TRUE(segments().exportSegment(0, QString::fromStdString(dir + "/a.dcm"), &error)) << error.toStdString();
  struct Copy {
    std::string name;
    bool patientB;
    std::string study, referencedSeries;  // "": as stored
    std::string seriesUid = {};             // the copy's own, set when written
  };
  std::vector<Copy> copies{{"other-patient", true, "", ""},
                           {"missing-series", true, "1.2.826.0.1.3680043.9.7781.2", "1.2.826.0.1.3680043.9.7781.99.99"},
                           {"other-frame", false, "", seriesA2}};
  for (Copy& c : copies) {
    DcmFileFormat f;
    ASSERT_TRUE(f.loadFile((dir + "/a.dcm").c_str()).good());
    DcmDataset* d = f.getDataset();
    char uid[100];
    if (c.patientB) {
      d->putAndInsertString(DCM_PatientName, "BRAVO^BEN");
      d->putAndInsertString(DCM_PatientID, "B-002");
    }
    c.seriesUid = dcmGenerateUniqueIdentifier(uid, SITE_SERIES_UID_ROOT);
    d->putAndInsertString(DCM_SeriesInstanceUID, c.seriesUid.c_str());
    d->putAndInsertString(DCM_SOPInstanceUID, dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT));
    if (!c.study.empty()) d->putAndInsertString(DCM_StudyInstanceUID, c.study.c_str());
    if (!c.referencedSeries.empty()) {
      DcmItem* ref = nullptr;
      ASSERT_TRUE(d->findOrCreateSequenceItem(DCM_ReferencedSeriesSequence, ref, 0).good());
      ref->putAndInsertString(DCM_SeriesInstanceUID, c.referencedSeries.c_str());
    }
    const std::string out = dir + "/" + c.name + ".dcm";
    ASSERT_TRUE(f.saveFile(out.c_str(), EXS_LittleEndianExplicit, EET_UndefinedLength, EGL_recalcGL, EPD_noChange, 0, 0,
                           EWM_updateMeta).good());
    server_->upload({out});
  }

  // The stored SEG alone, by a double-click: A's image series opens, then the segment.
  freshWindow();
  ui::PacsDialog* dialog = dialogOnStudy(studytest::kStudyA);
  ASSERT_TRUE(dialog);
  auto* table = child<QTableWidget>(dialog, "seriesTable");
  const int segRow = rowOf(table, seg);
  ASSERT_GE(segRow, 0);
  const QRect cellRect = table->visualItemRect(table->item(segRow, 2));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cellRect.center());
  QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cellRect.center());
  ASSERT_TRUE(wstest::waitFor([&] { return opened() && segments().count() == 1; }, 60000))
      << window->statusBar()->currentMessage().toStdString();
  EXPECT_EQ(window->series()->data.volume->seriesUid, studytest::kSeriesA);
  EXPECT_EQ(voxelSet(segments().labelMap(0)), grown);
  EXPECT_TRUE(window->measureTool()->measurements().lines.empty()) << "only what was asked for";

  // Retrieve and Open on one of the copies, alone; waits for the dialog named `box`.
  auto openAlone = [&](const std::string& study, const Copy& c, const char* box) -> QString {
    QPointer<ui::PacsDialog> d = dialogOnStudy(study);  // it goes once its folder is ready
    if (!d) return {};
    auto* t = child<QTableWidget>(d, "seriesTable");
    const int row = rowOf(t, c.seriesUid);
    EXPECT_GE(row, 0) << c.name << " is listed in the study";
    if (row < 0) return {};
    EXPECT_TRUE(t->item(row, 5)->text().startsWith("segmentation"));
    if (c.name == "other-patient") {
      // Orthanc files the relabelled copy as a study of patient B with A's UID: the dialog says so.
      auto* warning = child<QLabel>(d, "studyWarningLabel");
      EXPECT_TRUE(warning->isVisible() && warning->text().contains("A-001") && warning->text().contains("B-002"))
          << warning->text().toStdString();
    }
    if (c.name == "other-patient") d->grab().save(artifacts_ + "/pacs_objects_relabelled_" + QString::fromStdString(GetParam()) + ".png");
    t->clearSelection();
    t->selectRow(row);
    child<QPushButton>(d, "retrieveButton")->click();
    EXPECT_TRUE(wstest::waitFor([&] { return visibleBox(box) != nullptr; }, 60000))
        << c.name << ": " << window->statusBar()->currentMessage().toStdString();
    if (!visibleBox(box)) return {};
    const QString text = visibleBox(box)->text();
    visibleBox(box)->close();
    if (d) d->close();
    return text;
  };

  // Patient B's label on a SEG listed in A's study: opened with A's images, refused naming
  // both patients, nothing added.
  QString text = openAlone(studytest::kStudyA, copies[0], "segmentationMismatchDialog");
  EXPECT_TRUE(text.contains("BRAVO") && text.contains("B-002")) << text.toStdString();
  EXPECT_TRUE(text.contains("ALPHA") && text.contains("A-001")) << text.toStdString();
  EXPECT_EQ(segments().count(), 1) << "nothing added";

  // In B's study, made on a series the server does not hold: the error names it, nothing opens.
  text = openAlone("1.2.826.0.1.3680043.9.7781.2", copies[1], "pacsErrorDialog");
  EXPECT_TRUE(text.contains("1.2.826.0.1.3680043.9.7781.99.99") && text.contains("missing")) << text.toStdString();
  EXPECT_EQ(window->series()->data.volume->seriesUid, studytest::kSeriesA) << "nothing else opened";
  EXPECT_EQ(segments().count(), 1);

  // Naming A2 while in A's Frame of Reference: A2 opens (the study's document), the SEG is
  // refused naming both Frames of Reference.
  text = openAlone(studytest::kStudyA, copies[2], "segmentationMismatchDialog");
  EXPECT_EQ(window->series()->data.volume->seriesUid, seriesA2);
  EXPECT_TRUE(text.contains(QString::fromStdString(studytest::kFrameA)) && text.contains(QString::fromStdString(frameA2)))
      << text.toStdString();
  EXPECT_EQ(segments().count(), 1) << "nothing added";
}

INSTANTIATE_TEST_SUITE_P(Protocols, PacsObjectsGui, ::testing::Values("web", "dimse"));

}  // namespace
