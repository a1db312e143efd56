// Segment mode in the real window (ui/segment, docs/segment.md "In the workstation"): the
// sphere phantom of tests/ui/study_series.h (500 HU, radius 30 mm, in -1000 HU air on a
// 1.5 x 1.5 x 2 mm grid) written as real DICOM series of two patients, opened through the
// loader; grown by a synthetic click in the 3D view, painted and erased by synthetic drags
// in the axial pane. Truths: the analytic sphere and ball volumes, the voxels before each
// edit (undo and redo must give them back bit-equal), and the files read back by
// independent readers (io's NRRD loader, segment::readStl, DCMTK's dcmseg).
#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QStatusBar>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <atomic>
#include <cmath>
#include <cstdio>

#include <vtkRenderer.h>

#include "io/series.h"
#include "picking/surface.h"
#include "segment/grow.h"
#include "segment/measure.h"
#include "segment/mesh.h"
#include "segment/seg_dicom.h"
#include "tests/ui/mpr_test_support.h"
#include "tests/ui/study_series.h"
#include "ui/document/autosave.h"
#include "ui/document/session_file.h"
#include "ui/document/study_document.h"
#include "ui/segment/segment_tool.h"
#include "ui/segment/segments_dock.h"
#include "ui/views/mpr_view.h"

namespace {

using core::Vec3;
using ui::SegmentTool;

constexpr double kPi = 3.14159265358979323846;
double ballMm3(double r) { return 4.0 / 3.0 * kPi * r * r * r; }
constexpr double kVoxelMm3 = 1.5 * 1.5 * 2.0;

// A snapshot of one segment's voxels, compared bit for bit.
struct Voxels {
  std::array<int64_t, 3> lo{}, hi{};
  std::vector<uint8_t> inside;
  bool operator==(const Voxels& o) const { return lo == o.lo && hi == o.hi && inside == o.inside; }
};

class SegmentGuiTest : public wstest::WorkstationTest {
 protected:
  void open(const std::string& which) {
    bool opened = false;
    QObject scope;
    QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
    window->openFolder(studytest::seriesFolder(which));
    ASSERT_TRUE(wstest::waitFor([&] { return opened; }, 60000)) << "loading " << which << " timed out";
    window->setTransferFunction(segmentTf());
    window->renderAll();
    QApplication::processEvents();
  }
  // Faint (the pick's centre is the chord's middle) and visible from -600 HU, so the TF does
  // not narrow the grow's range below the 50 % edge at -250 HU.
  static picking::TransferFunction segmentTf() {
    picking::TransferFunction tf = wstest::faintTf();
    tf.scalarOpacity.points = {{-1000, 0.0}, {-600, 0.0}, {-400, 0.01}, {3000, 0.01}};
    return tf;
  }
  SegmentTool& tool() { return *window->segmentTool(); }
  // An edit started (what growAtSeed, growBy... returned) and its result arrived from the worker.
  bool edited(bool started) { return started && wstest::waitForSegmentEdit(*window); }
  bool grown(bool started) { return edited(started) && tool().count() > 0; }
  ui::MprView& axial() { return *window->mprView(render::PatientPlane::Axial); }
  ui::StudyDocument& document() { return *window->document(); }
  QUndoStack& history() { return *document().undoStack(); }
  QTableWidget& table() { return *window->findChild<QTableWidget*>("segmentsTable"); }
  double dockVolumeMl(int row) {
    QApplication::processEvents();
    return table().item(row, ui::SegmentsDock::Volume)->text().toDouble();
  }
  Voxels voxels(int row) {
    const ui::SegmentMask& m = *tool().segmentAt(row).mask;
    return {m.box.lo, m.box.hi, m.inside};
  }
  int64_t count(int row) { return tool().segmentAt(row).mask->voxelCount(); }
  void showCentralAxialSlice() {
    window->setDvrShown(false);
    axial().setCrosshair(wstest::kSphere.centreLps);
    QApplication::processEvents();
  }
  QPoint axialPixel(const Vec3& lps) {
    vtkRenderer* r = axial().renderer();
    r->SetWorldPoint(lps.x, lps.y, lps.z, 1);
    r->WorldToDisplay();
    double d[3];
    r->GetDisplayPoint(d);
    const double dpr = axial().vtkWidget()->devicePixelRatioF();
    return {int(std::lround(d[0] / dpr)), int(std::lround(axial().vtkWidget()->height() - d[1] / dpr))};
  }
  // A brush stroke in the axial pane through the given points (press, moves, release).
  void stroke(const std::vector<Vec3>& points) {
    std::vector<QPoint> px;
    for (const Vec3& p : points) px.push_back(axialPixel(p));
    mprtest::sendMouse(axial(), QEvent::MouseButtonPress, px.front(), Qt::LeftButton, Qt::LeftButton);
    for (size_t i = 1; i < px.size(); ++i)
      mprtest::sendMouse(axial(), QEvent::MouseMove, px[i], Qt::NoButton, Qt::LeftButton);
    mprtest::sendMouse(axial(), QEvent::MouseButtonRelease, px.back(), Qt::LeftButton, Qt::NoButton);
    QApplication::processEvents();
  }
  QMessageBox* visibleBox(const QString& objectName) {
    for (QMessageBox* box : window->findChildren<QMessageBox*>())
      if (box->objectName() == objectName && box->isVisible()) return box;
    return nullptr;
  }
  // The row's quantities, as the tool holds and the dock shows them, are segment::measure's
  // on its current mask (the independent truth: measured here from the voxels).
  void expectQuantitiesOfItsMask(int row) {
    const segment::Quantities truth = segment::measure(tool().labelMap(row), 1, window->series()->data.volume->view());
    const segment::Quantities* q = tool().quantitiesAt(row);
    ASSERT_NE(q, nullptr) << "no quantities for the current mask";
    EXPECT_EQ(q->voxels, truth.voxels);
    EXPECT_DOUBLE_EQ(q->mean, truth.mean);
    EXPECT_DOUBLE_EQ(q->surfaceMm2, truth.surfaceMm2);
    EXPECT_DOUBLE_EQ(q->maxDiameterMm, truth.maxDiameterMm);
    EXPECT_NEAR(dockVolumeMl(row), truth.volumeMl, 0.005);
  }
  std::shared_ptr<const picking::TriangleMesh> meshOf(int row) {
    for (const picking::Surface& s : tool().sceneSurfaces())
      if (s.name == tool().segmentAt(row).name) return s.mesh;
    return nullptr;
  }
  // The edit must be one step; undo gives `before` back bit-equal, redo `after`.
  void expectOneStepExact(int stepsBefore, int row, const Voxels& before) {
    ASSERT_EQ(history().index(), stepsBefore + 1);
    const Voxels after = voxels(row);
    EXPECT_FALSE(after == before);
    history().undo();
    QApplication::processEvents();
    EXPECT_TRUE(voxels(row) == before) << "undo did not give the voxels back";
    history().redo();
    QApplication::processEvents();
    EXPECT_TRUE(voxels(row) == after) << "redo did not give the edit back";
  }

  QTemporaryDir tmp_;
};

TEST_F(SegmentGuiTest, AClickOnTheSphereIn3DGrowsItWithinThreePercentAndUndoesExactly) {
  open("A");
  const int steps = history().index();
  tool().growAction()->trigger();  // as G does
  ASSERT_EQ(tool().mode(), SegmentTool::Mode::Grow);
  click(dvrCentre());
  ASSERT_TRUE(wstest::waitForSegmentEdit(*window));
  ASSERT_EQ(tool().count(), 1) << window->statusBar()->currentMessage().toStdString();
  EXPECT_EQ(history().index(), steps + 1);
  const double truthMl = ballMm3(wstest::kSphere.radiusMm) / 1000;
  const double ml = dockVolumeMl(0);
  std::printf("grown from the 3D click: %.3f ml (dock), analytic %.3f ml (%+.2f %%), %lld voxels\n", ml, truthMl,
              100 * (ml / truthMl - 1), static_cast<long long>(count(0)));
  EXPECT_NEAR(ml, truthMl, 0.03 * truthMl);
  const segment::Quantities* q = tool().quantitiesAt(0);
  ASSERT_NE(q, nullptr);
  EXPECT_NEAR(q->mean, 500, 60);
  EXPECT_NEAR(q->maxDiameterMm, 60, 4);
  std::printf("surface %.0f mm^2 (sphere %.0f), diameter %.1f mm, mean %.1f SD %.1f min %.0f max %.0f\n",
              q->surfaceMm2, 4 * kPi * 900, q->maxDiameterMm, q->mean, q->sd, q->min, q->max);
  // Drawn: its cut in the MPR panes, its surface in 3D; the click made no pick or slice.
  EXPECT_GT(tool().overlayPixels(0), 0);
  EXPECT_GT(tool().overlayPixels(1), 0);
  EXPECT_GT(tool().overlayPixels(2), 0);
  EXPECT_EQ(tool().surfacesShown(), 1);
  // The worker built the surface's pick hierarchy with it: the next pick builds none.
  EXPECT_TRUE(picking::surfacePrepared(tool().sceneSurfaces().at(0).mesh));
  EXPECT_TRUE(document().state().picks.empty());
  // A step holds pointers: the mask is the only copy of the voxels, cropped to its box.
  const ui::SegmentMask& mask = *tool().segmentAt(0).mask;
  std::printf("mask %zu bytes for %lld voxels (box %lld x %lld x %lld); the series' grid is %lld voxels\n", mask.bytes(),
              static_cast<long long>(count(0)), static_cast<long long>(mask.size()[0]),
              static_cast<long long>(mask.size()[1]), static_cast<long long>(mask.size()[2]),
              static_cast<long long>(mask.grid.voxelCount()));
  EXPECT_LT(mask.bytes(), size_t(mask.grid.voxelCount()) / 2);
  window->renderAll();
  saveArtifact("segment_grown_from_3d");
  const Voxels grown = voxels(0);
  history().undo();
  QApplication::processEvents();
  EXPECT_EQ(tool().count(), 0);
  EXPECT_EQ(tool().surfacesShown(), 0);
  EXPECT_EQ(tool().overlayPixels(0), 0);
  history().redo();
  QApplication::processEvents();
  ASSERT_EQ(tool().count(), 1);
  EXPECT_TRUE(voxels(0) == grown);
  EXPECT_NEAR(dockVolumeMl(0), ml, 1e-9);
}

// The grow runs on the worker (held at its start by the test's gate): the event loop keeps
// running (a timer fires, the panes redraw), a second grow is refused, the progress dialog
// comes after a second; the result is the synchronous segment::grow's on the same seed,
// voxel for voxel, with its quantities, in one step.
TEST_F(SegmentGuiTest, AGrowOnTheWorkerLeavesTheWindowLiveAndEqualsTheSynchronousGrowInOneStep) {
  open("A");
  std::atomic<bool> gateOpen{false};
  tool().setJobGate([&gateOpen] { return gateOpen.load(); });
  const int steps = history().index();
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
  timer.start(10);
  ASSERT_TRUE(tool().growAtSeed(wstest::kSphere.centreLps));
  EXPECT_TRUE(tool().busy());
  QProgressDialog* progress = window->findChild<QProgressDialog*>("segmentProgress");
  ASSERT_NE(progress, nullptr);
  ASSERT_TRUE(wstest::waitFor([&] { return progress->isVisible(); }, 10000)) << "no progress after a second";
  EXPECT_GT(ticks, 10) << "the event loop stood still while the grow ran";
  window->renderAll();  // the panes draw meanwhile
  EXPECT_TRUE(tool().busy());
  EXPECT_EQ(tool().count(), 0);
  EXPECT_EQ(history().index(), steps);
  EXPECT_FALSE(tool().growAtSeed(wstest::kSphere.centreLps + Vec3{5, 0, 0}));
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("still running")) << window->statusBar()->currentMessage().toStdString();
  saveArtifact("segment_grow_running");
  EXPECT_TRUE(progress->grab().save(QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts/segment_grow_progress.png"));
  gateOpen = true;
  ASSERT_TRUE(wstest::waitForSegmentEdit(*window));
  EXPECT_FALSE(progress->isVisible());
  ASSERT_EQ(tool().count(), 1);
  EXPECT_EQ(history().index(), steps + 1);

  segment::GrowOptions options;
  options.tf = &window->series()->scene.tf;
  const segment::GrowResult truth = segment::grow(window->series()->scene.volume, wstest::kSphere.centreLps, options);
  ASSERT_GT(truth.voxels, 0);
  const segment::LabelMap got = tool().labelMap(0);
  int64_t differ = 0;
  for (size_t n = 0; n < got.voxels.size(); ++n) differ += (got.voxels[n] != 0) != (truth.labels.voxels[n] != 0);
  EXPECT_EQ(differ, 0) << "the worker's grow differs from the synchronous one";
  EXPECT_EQ(count(0), truth.voxels);
  const segment::Quantities q = segment::measure(truth.labels, 1, window->series()->data.volume->view());
  ASSERT_NE(tool().quantitiesAt(0), nullptr);
  EXPECT_EQ(tool().quantitiesAt(0)->voxels, q.voxels);
  EXPECT_DOUBLE_EQ(tool().quantitiesAt(0)->mean, q.mean);
  EXPECT_DOUBLE_EQ(tool().quantitiesAt(0)->surfaceMm2, q.surfaceMm2);
  history().undo();
  QApplication::processEvents();
  EXPECT_EQ(tool().count(), 0);
  EXPECT_EQ(history().index(), steps);
}

// Cancel (the progress dialog's button) and opening another study or series while a grow
// runs discard its result: the documents are as they were (patient safety: a result never
// lands on another study).
TEST_F(SegmentGuiTest, CancelAndAnotherStudyOrSeriesDiscardTheRunningGrow) {
  open("A");
  std::atomic<bool> gateOpen{false};
  tool().setJobGate([&gateOpen] { return gateOpen.load(); });
  const ui::DocumentState before = document().state();
  const int steps = history().index();
  ASSERT_TRUE(tool().growAtSeed(wstest::kSphere.centreLps));
  QProgressDialog* progress = window->findChild<QProgressDialog*>("segmentProgress");
  ASSERT_NE(progress, nullptr);
  ASSERT_TRUE(wstest::waitFor([&] { return progress->isVisible(); }, 10000));
  QPushButton* cancel = progress->findChild<QPushButton*>();
  ASSERT_NE(cancel, nullptr);
  QTest::mouseClick(cancel, Qt::LeftButton);
  ASSERT_TRUE(wstest::waitForSegmentEdit(*window)) << "the cancelled grow never ended";
  EXPECT_EQ(tool().count(), 0);
  EXPECT_EQ(history().index(), steps);
  EXPECT_TRUE(document().state() == before);
  EXPECT_EQ(QApplication::overrideCursor(), nullptr);

  // Another patient's study opened while the grow runs: nothing lands on it, nor on A.
  ui::StudyDocument* studyA = &document();
  ASSERT_TRUE(tool().growAtSeed(wstest::kSphere.centreLps));
  open("B");
  gateOpen = true;
  ASSERT_TRUE(wstest::waitForSegmentEdit(*window));
  ASSERT_NE(&document(), studyA);
  EXPECT_EQ(tool().count(), 0);
  for (int i = 0; i < document().undoStack()->count(); ++i)
    EXPECT_NE(document().undoStack()->text(i), "Grow Segment") << "a step of study B";
  EXPECT_EQ(studyA->state().segments.size(), 0u);
  EXPECT_EQ(studyA->undoStack()->index(), steps);

  // Another series of the same study: the grow on A is not put on A2's grid either.
  open("A");
  gateOpen = false;
  ASSERT_TRUE(tool().growAtSeed(wstest::kSphere.centreLps));
  open("A2");
  gateOpen = true;
  ASSERT_TRUE(wstest::waitForSegmentEdit(*window));
  EXPECT_EQ(tool().count(), 0);
  EXPECT_EQ(history().index(), steps);
}

// An edit of the selected segment runs on the worker too; the segment recoloured meanwhile (its
// voxels the same) takes the edit, one changed by a brush stroke meanwhile does not.
TEST_F(SegmentGuiTest, AnEditIsCommittedOnlyIfItsSegmentsVoxelsAreStillThoseItStartedFrom) {
  open("A");
  showCentralAxialSlice();
  ASSERT_TRUE(grown(tool().growAtSeed(wstest::kSphere.centreLps)));
  std::atomic<bool> gateOpen{false};
  tool().setJobGate([&gateOpen] { return gateOpen.load(); });
  const Voxels sphere = voxels(0);
  const int64_t sphereVoxels = count(0);
  ASSERT_TRUE(tool().growBy(3));
  tool().recolour(0, {10, 200, 30});
  int steps = history().index();
  gateOpen = true;
  ASSERT_TRUE(wstest::waitForSegmentEdit(*window));
  EXPECT_EQ(history().index(), steps + 1);
  EXPECT_GT(count(0), sphereVoxels) << "the grow by 3 mm was not committed";
  EXPECT_EQ(tool().segmentAt(0).colour, (std::array<uint8_t, 3>{10, 200, 30}));
  history().undo();
  QApplication::processEvents();
  EXPECT_TRUE(voxels(0) == sphere);

  gateOpen = false;
  ASSERT_TRUE(tool().growBy(3));
  tool().setBrushRadiusMm(5);
  tool().paintAction()->trigger();
  stroke({Vec3{-25, -50, 35}});
  tool().setMode(SegmentTool::Mode::None);
  const Voxels painted = voxels(0);
  steps = history().index();
  gateOpen = true;
  ASSERT_TRUE(wstest::waitForSegmentEdit(*window));
  EXPECT_EQ(history().index(), steps) << "an edit of voxels that changed meanwhile was committed";
  EXPECT_TRUE(voxels(0) == painted);
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("changed meanwhile")) << window->statusBar()->currentMessage().toStdString();
}

// Closing the window while a grow runs (held at its start, or mid-grow) neither hangs nor
// touches freed memory (MALLOC_PERTURB_ in this test's environment).
TEST_F(SegmentGuiTest, ClosingTheWindowWhileAGrowRunsEndsCleanly) {
  open("A");
  std::atomic<bool> gateOpen{false};
  tool().setJobGate([&gateOpen] { return gateOpen.load(); });
  ASSERT_TRUE(tool().growAtSeed(wstest::kSphere.centreLps));
  QTest::qWait(50);
  window.reset();  // never opened the gate: the job ends by its cancel flag
  window = std::make_unique<ui::MainWindow>();
  window->resize(1100, 760);
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  open("A");
  ASSERT_TRUE(tool().growAtSeed(wstest::kSphere.centreLps));  // ungated: closed mid-way
  window.reset();
  QApplication::processEvents();  // a result posted to the gone tool is dropped with it
  SUCCEED();
}

// What was derived from a mask is found again at undo and redo: the same surface object (no
// mesh, BVH or polydata built anew) and the quantities of the restored mask, at once.
TEST_F(SegmentGuiTest, UndoAndRedoFindTheDerivedSurfaceAndQuantitiesAgainAtOnce) {
  open("A");
  ASSERT_TRUE(grown(tool().growAtSeed(wstest::kSphere.centreLps)));
  const auto grownMesh = meshOf(0);
  ASSERT_NE(grownMesh, nullptr);
  ASSERT_TRUE(edited(tool().growBy(3)));
  const auto dilatedMesh = meshOf(0);
  ASSERT_NE(dilatedMesh, nullptr);
  ASSERT_NE(dilatedMesh, grownMesh);
  const auto expectNow = [&](const std::shared_ptr<const picking::TriangleMesh>& mesh, const char* step) {
    QApplication::processEvents();
    EXPECT_FALSE(tool().deriving()) << step << ": derived anew";
    EXPECT_EQ(meshOf(0), mesh) << step << ": another surface object";
    expectQuantitiesOfItsMask(0);
  };
  history().undo();
  expectNow(grownMesh, "undo of the dilation");
  history().redo();
  expectNow(dilatedMesh, "redo of the dilation");
  history().undo();
  history().undo();  // the grow: no segment
  QApplication::processEvents();
  ASSERT_EQ(tool().count(), 0);
  history().redo();
  ASSERT_EQ(tool().count(), 1);
  expectNow(grownMesh, "redo of the grow");
}

// A brush stroke's end is derived on the worker (held by the gate): the window stays live
// (a 10 ms timer fires), the dock says "computing...", the previous surface stays drawn; the
// result is the painted mask's. Undone before its derive finished, the result is not
// installed (the restored mask's quantities and surface stay), and the redo finds it.
TEST_F(SegmentGuiTest, AStrokesEndIsDerivedOnTheWorkerAndAnUndoneResultIsNotInstalled) {
  open("A");
  showCentralAxialSlice();
  ASSERT_TRUE(grown(tool().growAtSeed(wstest::kSphere.centreLps)));
  const auto grownMesh = meshOf(0);
  std::atomic<bool> gateOpen{false};
  tool().setJobGate([&gateOpen] { return gateOpen.load(); });
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
  timer.start(10);
  tool().setBrushRadiusMm(8);
  tool().paintAction()->trigger();
  stroke({Vec3{-20, -45, 35}, Vec3{-18, -46, 35}});
  EXPECT_TRUE(tool().deriving());
  EXPECT_TRUE(tool().derivePending(0));
  EXPECT_EQ(tool().quantitiesAt(0), nullptr) << "the stroke's end was derived on the GUI thread";
  QApplication::processEvents();
  EXPECT_EQ(table().item(0, ui::SegmentsDock::Volume)->text(), "computing...");
  EXPECT_TRUE(table().grab().save(QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts/segment_dock_computing.png"));
  EXPECT_EQ(meshOf(0), grownMesh) << "the previous surface is no longer drawn";
  const int before = ticks;
  EXPECT_TRUE(wstest::waitFor([&] { return ticks > before + 10; }, 5000)) << "the event loop stood still";
  EXPECT_TRUE(tool().deriving());
  gateOpen = true;
  ASSERT_TRUE(wstest::waitForSegmentsDerived(*window));
  expectQuantitiesOfItsMask(0);
  const auto paintedMesh = meshOf(0);
  ASSERT_NE(paintedMesh, nullptr);
  EXPECT_NE(paintedMesh, grownMesh);
  EXPECT_EQ(paintedMesh->triangles.size(), segment::labelSurface(tool().labelMap(0), 1, 0.5).triangles.size());
  EXPECT_TRUE(picking::surfacePrepared(paintedMesh)) << "the worker built no pick hierarchy";

  // Another stroke, undone while its derive is held.
  gateOpen = false;
  stroke({Vec3{-10, -52, 35}});
  const Voxels stroked = voxels(0);
  ASSERT_TRUE(tool().deriving());
  history().undo();
  QApplication::processEvents();
  EXPECT_EQ(meshOf(0), paintedMesh);
  expectQuantitiesOfItsMask(0);
  gateOpen = true;
  ASSERT_TRUE(wstest::waitForSegmentsDerived(*window));  // the undone stroke's result arrived
  EXPECT_EQ(meshOf(0), paintedMesh) << "the undone stroke's surface was installed";
  expectQuantitiesOfItsMask(0);
  history().redo();
  QApplication::processEvents();
  ASSERT_TRUE(voxels(0) == stroked);
  EXPECT_FALSE(tool().deriving()) << "the redo derived the stroke again";
  expectQuantitiesOfItsMask(0);
}

// Undo past the states whose derived data is kept (the last four masks): the restored mask is
// derived on the worker while the window stays live; of a chain of undos the newest state wins.
TEST_F(SegmentGuiTest, AnUndoToAStateNoLongerKeptIsDerivedOnTheWorkerAndTheNewestWins) {
  open("A");
  showCentralAxialSlice();
  ASSERT_TRUE(grown(tool().growAtSeed(wstest::kSphere.centreLps)));
  tool().setBrushRadiusMm(4);
  tool().paintAction()->trigger();
  for (int n = 0; n < 5; ++n) {
    stroke({Vec3{-25.0 + 4 * n, -45, 35}});
    ASSERT_TRUE(wstest::waitForSegmentsDerived(*window));
  }
  tool().setMode(SegmentTool::Mode::None);
  std::atomic<int> jobsLetThrough{0};  // each job that starts takes one
  tool().setJobGate([&jobsLetThrough] {
    int n = jobsLetThrough.load();
    while (n > 0 && !jobsLetThrough.compare_exchange_weak(n, n - 1)) {
    }
    return n > 0;
  });
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
  timer.start(10);
  for (int n = 0; n < 3; ++n) {  // the last four masks: found again
    history().undo();
    QApplication::processEvents();
    EXPECT_FALSE(tool().deriving()) << "undo " << n + 1;
  }
  const auto shownMesh = meshOf(0);  // the second stroke's
  history().undo();  // the first stroke's mask: no longer kept
  QApplication::processEvents();
  EXPECT_TRUE(tool().deriving());
  history().undo();  // the grow's: the newest state, derived after the first stroke's
  QApplication::processEvents();
  EXPECT_EQ(tool().quantitiesAt(0), nullptr);
  const int before = ticks;
  EXPECT_TRUE(wstest::waitFor([&] { return ticks > before + 10; }, 5000)) << "the event loop stood still";
  // The first stroke's derive finishes: its mask is no longer the segment's, so nothing changes.
  int changes = 0;
  QObject scope;
  QObject::connect(&tool(), &SegmentTool::segmentsChanged, &scope, [&changes] { ++changes; });
  jobsLetThrough = 1;
  ASSERT_TRUE(wstest::waitFor([&] { return changes > 0; }, 30000));
  EXPECT_TRUE(tool().deriving()) << "the grow's mask is not being derived";
  EXPECT_EQ(tool().quantitiesAt(0), nullptr);
  EXPECT_EQ(meshOf(0), shownMesh) << "the first stroke's surface was installed over the grow's mask";
  jobsLetThrough = 1;
  ASSERT_TRUE(wstest::waitForSegmentsDerived(*window));
  EXPECT_EQ(tool().count(), 1);
  expectQuantitiesOfItsMask(0);
  EXPECT_EQ(meshOf(0)->triangles.size(), segment::labelSurface(tool().labelMap(0), 1, 0.5).triangles.size());
}

TEST_F(SegmentGuiTest, BrushPaintAndEraseChangeTheVoxelsByTheBallAndEachDragIsOneExactStep) {
  open("A");
  showCentralAxialSlice();
  ASSERT_TRUE(grown(tool().growAtSeed(wstest::kSphere.centreLps)));
  const int64_t sphere = count(0);
  const double radius = 8;
  tool().setBrushRadiusMm(radius);
  const double ball = ballMm3(radius) / kVoxelMm3;

  // Paint in air beside the sphere: the whole ball is added (a drag with moves: one step).
  const Vec3 air{-20, -45, 35};
  tool().paintAction()->trigger();
  int steps = history().index();
  Voxels before = voxels(0);
  stroke({air, air, air});
  const int64_t painted = count(0) - sphere;
  std::printf("paint: +%lld voxels, ball %.1f (%+.2f %%)\n", static_cast<long long>(painted), ball,
              100 * (painted / ball - 1));
  EXPECT_NEAR(double(painted), ball, 0.05 * ball);
  expectOneStepExact(steps, 0, before);
  window->renderAll();
  saveArtifact("segment_painted");

  // Erase the same ball: exactly the sphere again.
  tool().eraseAction()->trigger();
  steps = history().index();
  before = voxels(0);
  stroke({air});
  EXPECT_EQ(count(0), sphere);
  expectOneStepExact(steps, 0, before);

  // Erase a ball inside the sphere.
  steps = history().index();
  before = voxels(0);
  stroke({wstest::kSphere.centreLps});
  const int64_t erased = sphere - count(0);
  std::printf("erase: -%lld voxels, ball %.1f (%+.2f %%)\n", static_cast<long long>(erased), ball,
              100 * (erased / ball - 1));
  EXPECT_NEAR(double(erased), ball, 0.05 * ball);
  expectOneStepExact(steps, 0, before);
  window->renderAll();
  saveArtifact("segment_erased");

  // A long drag is still one step.
  tool().paintAction()->trigger();
  steps = history().index();
  before = voxels(0);
  stroke({Vec3{-25, -45, 35}, Vec3{-20, -48, 35}, Vec3{-15, -50, 35}, Vec3{-10, -52, 35}});
  expectOneStepExact(steps, 0, before);
}

TEST_F(SegmentGuiTest, GrowShrinkSmoothIslandRenameRecolourDeleteAreExactSteps) {
  open("A");
  showCentralAxialSlice();
  ASSERT_TRUE(grown(tool().growAtSeed(wstest::kSphere.centreLps)));
  // The grown sphere's equivalent radius: d mm moves its surface to r + d, within 5 % in volume
  // (segment::dilate/erode measure between voxel centres: measured -3 % / +4 % at 3 mm).
  const double rGrown = std::cbrt(3 * count(0) * kVoxelMm3 / (4 * kPi));

  int steps = history().index();
  Voxels before = voxels(0);
  ASSERT_TRUE(edited(tool().growBy(3)));
  std::printf("grow 3 mm: %.1f ml, sphere of %.1f mm %.1f ml\n", dockVolumeMl(0), rGrown + 3, ballMm3(rGrown + 3) / 1000);
  EXPECT_NEAR(count(0) * kVoxelMm3, ballMm3(rGrown + 3), 0.05 * ballMm3(rGrown + 3));
  expectOneStepExact(steps, 0, before);
  history().undo();
  QApplication::processEvents();

  steps = history().index();
  before = voxels(0);
  ASSERT_TRUE(edited(tool().growBy(-3)));
  std::printf("shrink 3 mm: %.1f ml, sphere of %.1f mm %.1f ml\n", dockVolumeMl(0), rGrown - 3, ballMm3(rGrown - 3) / 1000);
  EXPECT_NEAR(count(0) * kVoxelMm3, ballMm3(rGrown - 3), 0.05 * ballMm3(rGrown - 3));
  expectOneStepExact(steps, 0, before);

  // An island (a painted ball apart from the sphere), then keep the largest.
  tool().setBrushRadiusMm(5);
  tool().paintAction()->trigger();
  stroke({Vec3{-25, -50, 35}});
  tool().setMode(SegmentTool::Mode::None);
  const int64_t withIsland = count(0);
  steps = history().index();
  before = voxels(0);
  ASSERT_TRUE(edited(tool().keepLargestIsland()));
  EXPECT_LT(count(0), withIsland);
  expectOneStepExact(steps, 0, before);

  steps = history().index();
  before = voxels(0);
  ASSERT_TRUE(edited(tool().smooth(2)));
  expectOneStepExact(steps, 0, before);

  // Rename (through the dock's cell), recolour, delete: steps of the document too.
  const ui::DocumentState named = document().state();
  table().item(0, ui::SegmentsDock::Name)->setText("Sphere");
  QApplication::processEvents();
  EXPECT_EQ(tool().segmentAt(0).name, "Sphere");
  tool().recolour(0, {10, 200, 30});
  tool().remove(0);
  EXPECT_EQ(tool().count(), 0);
  const std::array<uint8_t, 3> green{10, 200, 30};
  history().undo();  // the delete
  ASSERT_EQ(tool().count(), 1);
  EXPECT_EQ(tool().segmentAt(0).colour, green);
  history().undo();  // the colour
  EXPECT_NE(tool().segmentAt(0).colour, green);
  EXPECT_EQ(tool().segmentAt(0).name, "Sphere");
  history().undo();  // the name
  QApplication::processEvents();
  EXPECT_TRUE(document().state() == named);
  EXPECT_EQ(tool().segmentAt(0).mask, named.segments[0].mask);  // the same voxels, not a copy
}

TEST_F(SegmentGuiTest, ExportedAsNrrdStlAndSegReadsBackAndASegOfAnotherPatientIsRefused) {
  open("A");
  showCentralAxialSlice();
  ASSERT_TRUE(grown(tool().growAtSeed(wstest::kSphere.centreLps)));
  const segment::LabelMap label = tool().labelMap(0);
  const int64_t labelled = count(0);
  QString error;
  const QString nrrd = tmp_.path() + "/sphere.nrrd", stl = tmp_.path() + "/sphere.stl", seg = tmp_.path() + "/sphere.dcm";
  ASSERT_TRUE(tool().exportSegment(0, nrrd, &error)) << error.toStdString();
  ASSERT_TRUE(tool().exportSegment(0, stl, &error)) << error.toStdString();
  ASSERT_TRUE(tool().exportSegment(0, seg, &error)) << error.toStdString();

  // NRRD through io's own loader: on the series' grid, the same voxels.
  const std::vector<io::SeriesInfo> found = io::scanFolder(nrrd.toStdString());
  ASSERT_EQ(found.size(), 1u);
  const auto back = io::loadSeries(found[0]);
  ASSERT_EQ(back->grid.dims, label.grid.dims);
  EXPECT_NEAR(back->grid.originLps.x, label.grid.originLps.x, 1e-6);
  int64_t differ = 0;
  for (int64_t n = 0; n < back->voxelCount(); ++n) differ += (back->valueAt(n) != 0) != (label.voxels[size_t(n)] != 0);
  EXPECT_EQ(differ, 0);
  // STL: closed, enclosing the label's volume within 3 %, and the surface the 3D view draws.
  const segment::Mesh mesh = segment::readStl(stl.toStdString());
  EXPECT_EQ(segment::openOrInconsistentEdges(mesh), 0);
  const segment::Mesh meshed = segment::labelSurface(label, 1, 0.5);
  EXPECT_EQ(mesh.triangles.size(), meshed.triangles.size());
  ASSERT_EQ(tool().sceneSurfaces().size(), 1u);
  EXPECT_EQ(mesh.triangles.size(), tool().sceneSurfaces()[0].mesh->triangles.size());
  EXPECT_NEAR(segment::enclosedVolumeMm3(mesh), labelled * kVoxelMm3, 0.03 * labelled * kVoxelMm3);
  // SEG read back by dcmseg onto the grid: the same voxels.
  const segment::LabelMap fromSeg = segment::readSegmentation(seg.toStdString(), label.grid);
  differ = 0;
  for (size_t n = 0; n < label.voxels.size(); ++n) differ += (fromSeg.voxels[n] != 0) != (label.voxels[n] != 0);
  EXPECT_EQ(differ, 0);

  // File > Open Segmentation on the same study while its segment is there: nothing added
  // twice, no step. With the segment removed: it comes back, the same voxels, one step.
  const Voxels grown = voxels(0);
  int steps = history().index();
  ASSERT_TRUE(window->openSegmentation(seg));
  EXPECT_EQ(tool().count(), 1);
  EXPECT_EQ(history().index(), steps);
  tool().remove(0);
  ASSERT_EQ(tool().count(), 0);
  steps = history().index();
  ASSERT_TRUE(window->openSegmentation(seg));
  ASSERT_EQ(tool().count(), 1);
  EXPECT_EQ(history().index(), steps + 1);
  EXPECT_TRUE(voxels(0) == grown);

  // Another patient's study: refused, naming both patients, nothing added.
  open("B");
  const int before = tool().count();
  EXPECT_FALSE(window->openSegmentation(seg));
  QApplication::processEvents();
  QMessageBox* box = visibleBox("segmentationMismatchDialog");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains("ALPHA")) << box->text().toStdString();
  EXPECT_TRUE(box->text().contains("BRAVO")) << box->text().toStdString();
  EXPECT_EQ(tool().count(), before);
  box->close();
}

TEST_F(SegmentGuiTest, SegmentsAreBoundToTheirFrameOfReferenceAndASessionReopensThemEqual) {
  open("A");
  showCentralAxialSlice();
  ASSERT_TRUE(grown(tool().growAtSeed(wstest::kSphere.centreLps)));
  tool().setBrushRadiusMm(6);
  tool().paintAction()->trigger();
  stroke({Vec3{-20, -45, 35}, Vec3{-15, -48, 35}});
  tool().setMode(SegmentTool::Mode::None);
  const ui::DocumentState made = document().state();

  // Autosave: written fast (it runs within 250 ms of every change) and read back equal.
  QElapsedTimer timer;
  timer.start();
  window->autosave()->writeNow();
  const double ms = timer.nsecsElapsed() / 1e6;
  std::printf("autosave with a segment of %lld voxels: %.1f ms\n", static_cast<long long>(count(0)), ms);
  EXPECT_LT(ms, 100);
  const std::optional<ui::Session> saved = window->autosave()->leftBehind(document().key());
  ASSERT_TRUE(saved);
  EXPECT_TRUE(saved->document.segments == made.segments);

  // A session file, opened in a new window: the same segments, voxel for voxel.
  const QString path = tmp_.path() + "/with-segment.sightline.json";
  QString error;
  ASSERT_TRUE(window->saveSession(path, &error)) << error.toStdString();
  std::printf("session with the segment: %lld bytes\n", static_cast<long long>(QFileInfo(path).size()));
  // Another series of the study in another Frame of Reference: listed, not drawn.
  open("A2");
  ASSERT_EQ(tool().count(), 1);
  EXPECT_FALSE(tool().onSeries(0));
  EXPECT_EQ(tool().overlayPixels(0), 0);
  EXPECT_EQ(tool().surfacesShown(), 0);
  window->renderAll();
  saveArtifact("segment_other_frame_of_reference");

  window = std::make_unique<ui::MainWindow>();
  window->resize(1100, 760);
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  bool opened = false;
  QObject scope;
  QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
  ASSERT_TRUE(window->openSession(path));
  ASSERT_TRUE(wstest::waitFor([&] { return opened; }, 60000));
  QApplication::processEvents();
  ASSERT_EQ(tool().count(), 1);
  EXPECT_TRUE(document().state().segments == made.segments);
  EXPECT_TRUE(tool().onSeries(0));
  EXPECT_GT(tool().overlayPixels(0), 0);
  ASSERT_TRUE(wstest::waitForSegmentsDerived(*window));  // a session's masks: derived on the worker
  expectQuantitiesOfItsMask(0);
  EXPECT_EQ(tool().surfacesShown(), 1);
  window->renderAll();
  saveArtifact("segment_session_reopened");
}

}  // namespace
