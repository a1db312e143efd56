// The study is the document (ui/document), in the real window: three real DICOM series
// written here (study A, a second series of A in another Frame of Reference, and study B of
// another patient), opened through the loader, edited with the tools' own code paths and
// synthetic mouse events. Truths: what was there before (undo must give it back bit-equal,
// exports byte-identical), the patients written into the files, and what the panes draw.
#include <QAbstractButton>
#include <QAction>
#include <QFile>
#include <QMessageBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <vector>

#include <vtkCamera.h>

#include "markups/markups_file.h"
#include "pacs/sr_writer.h"
#include "phantom/dicom_writer.h"
#include "tests/ui/measure_fixture.h"
#include "tests/ui/mpr_test_support.h"
#include "tests/ui/study_series.h"
#include "ui/document/document_library.h"
#include "ui/document/study_document.h"
#include "ui/rendering/tf_editor.h"
#include "ui/rendering/tf_file.h"
#include "ui/trace/curve_editor.h"
#include "ui/views/oblique_mpr.h"

namespace {

using core::Vec3;
using ui::DocumentState;
using ui::MeasureTool;
using ui::MprView;

class DocumentTest : public wstest::WorkstationTest {
 protected:
  void open(const std::string& which) {
    bool opened = false;
    QObject scope;
    QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
    window->openFolder(studytest::seriesFolder(which));
    ASSERT_TRUE(wstest::waitFor([&] { return opened; }, 60000)) << "loading " << which << " timed out";
    window->setTransferFunction(wstest::faintTf());
    window->renderAll();
    QApplication::processEvents();
  }
  MeasureTool& tool() { return *window->measureTool(); }
  MprView& axial() { return *window->mprView(render::PatientPlane::Axial); }
  ui::StudyDocument& document() { return *window->document(); }
  QUndoStack& history() { return *document().undoStack(); }
  // Points on the axial slice through the sphere's centre, at pixel centres of the pane.
  Vec3 onAxial(int dx, int dy) {
    const QPoint c(axial().vtkWidget()->width() / 2, axial().vtkWidget()->height() / 2);
    return axial().widgetToLps(c + QPoint(dx, dy));
  }
  void showCentralAxialSlice() {
    window->setDvrShown(false);  // the tests that edit in the panes need no 3D frames
    axial().setCrosshair(wstest::kSphere.centreLps);
    QApplication::processEvents();
  }
  void placeRuler(const Vec3& a, const Vec3& b) {
    tool().setKind(MeasureTool::Kind::Ruler);
    tool().placePoint(a);
    tool().placePoint(b);
    tool().setKind(MeasureTool::Kind::None);
  }
  void placeAngle(const Vec3& a, const Vec3& v, const Vec3& b) {
    tool().setKind(MeasureTool::Kind::Angle);
    tool().placePoint(a);
    tool().placePoint(v);
    tool().placePoint(b);
    tool().setKind(MeasureTool::Kind::None);
  }
  void dragInAxial(const QPoint& from, const QPoint& to) { mprtest::sendLeftDrag(axial(), from, to); }
  QByteArray exported(const QString& name) {
    const QString path = tmp_.path() + "/" + name + ".mrk.json";
    QString error;
    EXPECT_TRUE(window->exportPicks(path, &error)) << error.toStdString();
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return f.readAll();
  }
  // Every ruler or angle label any view of the window draws.
  QStringList labelsDrawn() {
    QStringList all = measuretest::measureLabels(window->dvrView()->vtkWidget());
    for (auto plane : {render::PatientPlane::Axial, render::PatientPlane::Coronal, render::PatientPlane::Sagittal})
      all += measuretest::measureLabels(window->mprView(plane)->vtkWidget());
    return all;
  }
  // Every text every view of the window draws (labels, corner annotations).
  QString textsDrawn() {
    QStringList all;
    std::vector<QVTKOpenGLNativeWidget*> widgets{window->dvrView()->vtkWidget(), window->pickedView()->vtkWidget()};
    for (auto plane : {render::PatientPlane::Axial, render::PatientPlane::Coronal, render::PatientPlane::Sagittal})
      widgets.push_back(window->mprView(plane)->vtkWidget());
    for (QVTKOpenGLNativeWidget* w : widgets)
      for (vtkTextActor* t : measuretest::textActors(w)) all << QString::fromUtf8(t->GetInput());
    return all.join("\n");
  }
  QMessageBox* visibleBox(const QString& objectName) {
    for (QMessageBox* box : window->findChildren<QMessageBox*>())
      if (box->objectName() == objectName && box->isVisible()) return box;
    return nullptr;
  }

  QTemporaryDir tmp_;
};

TEST_F(DocumentTest, NothingOfOneStudyReachesAnotherAndReopeningGivesItBackExactly) {
  open("A");
  ui::StudyDocument* a = window->document();
  click(dvrCentre());
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
  showCentralAxialSlice();
  placeRuler(onAxial(-40, 0), onAxial(30, 10));
  placeAngle(onAxial(-20, -30), onAxial(0, 0), onAxial(25, -28));
  window->curveEditor()->setControlPoints({onAxial(-30, 30), onAxial(0, 35), onAxial(30, 30)});
  QApplication::processEvents();
  const DocumentState madeOnA = a->state();
  ASSERT_EQ(madeOnA.picks.size(), 1u);
  ASSERT_EQ(madeOnA.lines.size(), 1u);
  ASSERT_EQ(madeOnA.angles.size(), 1u);
  ASSERT_EQ(madeOnA.curve.size(), 3u);
  ASSERT_EQ(labelsDrawn().size(), 2 * 4) << "A's ruler and angle in the 3D view and the three panes";
  const QByteArray exportOfA = exported("a");
  EXPECT_TRUE(exportOfA.contains("A-001"));

  open("B");
  EXPECT_NE(window->document(), a);
  EXPECT_TRUE(window->document()->state().empty());
  EXPECT_EQ(tool().count(), 0);
  EXPECT_FALSE(window->curveEditor()->hasCurve());
  EXPECT_TRUE(window->markupsOfSeries().empty());
  EXPECT_TRUE(labelsDrawn().isEmpty()) << labelsDrawn().join(", ").toStdString();
  EXPECT_EQ(window->findChild<QTableWidget*>("measurementsTable")->rowCount(), 0);
  EXPECT_EQ(history().count(), 1) << "B's history holds its own transfer function and none of A's steps";
  const QByteArray exportOfB = exported("b");
  EXPECT_FALSE(exportOfB.contains("A-001"));
  EXPECT_TRUE(markups::readMarkupsFile((tmp_.path() + "/b.mrk.json").toStdString()).empty());
  EXPECT_TRUE(window->windowTitle().contains("BRAVO, BEN")) << window->windowTitle().toStdString();
  EXPECT_FALSE(window->windowTitle().contains("ALPHA"));
  EXPECT_FALSE(textsDrawn().contains("ALPHA"));

  open("A");
  EXPECT_EQ(window->document(), a);
  EXPECT_TRUE(a->state() == madeOnA) << "reopening A gives its document back as it was";
  EXPECT_EQ(exported("a-again"), exportOfA);
  EXPECT_EQ(tool().count(), 2);
  EXPECT_TRUE(window->curveEditor()->hasCurve());
  EXPECT_TRUE(window->documents()->undoAction()->isEnabled());
  window->setDvrShown(false);
  window->renderAll();
  QApplication::processEvents();
  EXPECT_EQ(labelsDrawn().size(), 2 * 4);
}

TEST_F(DocumentTest, EveryEditIsOneStepThatUndoesAndRedoesExactly) {
  open("A");
  const int start = history().count();  // opening set its transfer function: one step
  std::vector<DocumentState> states{document().state()};
  std::vector<QByteArray> exports{exported("0")};
  const auto step = [&](const char* what) {
    QApplication::processEvents();
    states.push_back(document().state());
    exports.push_back(exported(QString::number(states.size() - 1)));
    EXPECT_EQ(history().count() - start, int(states.size()) - 1) << what << " is one step";
    EXPECT_TRUE(states.back() != states[states.size() - 2]) << what << " changed nothing";
  };
  // What the window shows must be what the document holds: the scene's transfer function,
  // every pane's slab, the oblique planes.
  const auto shows = [&](const DocumentState& s) {
    const picking::Scene& scene = window->series()->scene;
    if (!s.rendering || !ui::sameTransferFunction(scene.tf, s.rendering->tf) ||
        scene.sampleDistanceMm != s.rendering->sampleDistanceMm || scene.blend != s.rendering->blend)
      return false;
    const std::array<ui::MprView*, 4> panes{&axial(), window->mprView(render::PatientPlane::Coronal),
                                            window->mprView(render::PatientPlane::Sagittal), window->pickedView()};
    for (size_t i = 0; i < 4; ++i)
      if (panes[i]->slab() != s.slabs[i]) return false;
    return window->obliqueMpr()->frame() == s.oblique;
  };
  click(dvrCentre());
  step("a pick");
  showCentralAxialSlice();
  const Vec3 end = onAxial(-40, 0);
  placeRuler(end, onAxial(30, 10));
  step("a ruler");
  placeAngle(onAxial(-20, -30), onAxial(0, 0), onAxial(25, -28));
  step("an angle");
  // A drag of the ruler's end with the mouse, many moves: one step.
  dragInAxial(axial().lpsToWidget(end).toPoint(), axial().lpsToWidget(end).toPoint() + QPoint(-17, 21));
  step("dragging a ruler's end");
  EXPECT_TRUE(document().state().lines[0].pointsLps[0].x != end.x || document().state().lines[0].pointsLps[0].y != end.y);
  tool().remove(1);
  step("deleting the angle");
  const Vec3 c0 = onAxial(-30, 45), c1 = onAxial(0, 60), c2 = onAxial(30, 45);
  window->curveEditor()->setControlPoints({c0, c1, c2});
  step("a curve");
  dragInAxial(axial().lpsToWidget(c1).toPoint(), axial().lpsToWidget(c1).toPoint() + QPoint(6, 14));
  step("dragging a curve point");
  window->curveEditor()->removeControlPoint(0);
  step("removing a curve point");
  window->measureTool()->clear();
  step("clearing the measurements");
  window->setPreset("ct-bone");
  step("a preset");
  // An opacity point dragged with the mouse, many moves: one step.
  auto* editor = window->findChild<ui::TfEditor*>();
  ASSERT_NE(editor, nullptr);
  const auto& first = editor->opacity().points;
  ASSERT_GE(first.size(), 3u);
  QTest::mouseDClick(editor, Qt::LeftButton, Qt::NoModifier, QPoint(editor->width() / 2, editor->height() / 3));
  step("adding an opacity point");
  const QPoint grab(editor->width() / 2, editor->height() / 3);
  QTest::mousePress(editor, Qt::LeftButton, Qt::NoModifier, grab);
  for (int k = 1; k <= 4; ++k) {
    QMouseEvent move(QEvent::MouseMove, QPointF(grab + QPoint(3 * k, 4 * k)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(editor, &move);
  }
  QTest::mouseRelease(editor, Qt::LeftButton, Qt::NoModifier, grab + QPoint(12, 16));
  step("dragging an opacity point");
  mprtest::sendKey(axial(), Qt::Key_BracketRight);  // 2 mm thicker: a MIP slab
  step("a slab");
  window->obliqueMpr()->rotate(render::MprPane::Axial, 25);  // what a handle drag does
  step("turning the planes");
  ASSERT_TRUE(shows(states.back()));

  // Views are not steps: the camera, zoom and scrolling change nothing in the document.
  const int steps = history().count();
  vtkCamera* camera = window->dvrView()->renderer()->GetActiveCamera();
  camera->Azimuth(30);
  window->dvrView()->render();
  mprtest::sendWheel(axial(), QPoint(axial().vtkWidget()->width() / 2, 40), 120);
  QApplication::processEvents();
  EXPECT_EQ(history().count(), steps);
  EXPECT_TRUE(document().state() == states.back());

  QAction* undo = window->documents()->undoAction();
  QAction* redo = window->documents()->redoAction();
  for (size_t i = states.size() - 1; i > 0; --i) {
    ASSERT_TRUE(undo->isEnabled());
    undo->trigger();
    QApplication::processEvents();
    EXPECT_TRUE(document().state() == states[i - 1]) << "undo to step " << i - 1;
    EXPECT_TRUE(shows(states[i - 1])) << "undo to step " << i - 1;
    EXPECT_EQ(exported("u"), exports[i - 1]) << "undo to step " << i - 1;
  }
  EXPECT_EQ(history().index(), start) << "back where the test began, the opening's own step left";
  for (size_t i = 1; i < states.size(); ++i) {
    ASSERT_TRUE(redo->isEnabled());
    redo->trigger();
    QApplication::processEvents();
    EXPECT_TRUE(document().state() == states[i]) << "redo to step " << i;
    EXPECT_TRUE(shows(states[i])) << "redo to step " << i;
    EXPECT_EQ(exported("r"), exports[i]) << "redo to step " << i;
  }
  EXPECT_FALSE(redo->isEnabled());
  // The keys: Ctrl+Z takes one step back, Ctrl+Y and Ctrl+Shift+Z forward again.
  EXPECT_TRUE(undo->shortcuts().contains(QKeySequence("Ctrl+Z")));
  EXPECT_TRUE(redo->shortcuts().contains(QKeySequence("Ctrl+Y")));
  EXPECT_TRUE(redo->shortcuts().contains(QKeySequence("Ctrl+Shift+Z")));
}

TEST_F(DocumentTest, MarkupsOfAnotherPatientAreRefusedNamingBoth) {
  open("A");
  showCentralAxialSlice();
  placeRuler(onAxial(-40, 0), onAxial(30, 10));
  exported("a");
  open("B");
  const DocumentState before = window->document()->state();
  const int steps = history().count();
  EXPECT_FALSE(window->openMarkups(tmp_.path() + "/a.mrk.json"));
  QMessageBox* box = visibleBox("markupsMismatchDialog");
  ASSERT_NE(box, nullptr) << "the refusal is a dialog";
  EXPECT_TRUE(box->text().contains("ALPHA, ANNA (ID A-001)")) << box->text().toStdString();
  EXPECT_TRUE(box->text().contains("BRAVO, BEN (ID B-002)")) << box->text().toStdString();
  box->close();
  EXPECT_TRUE(window->document()->state() == before);
  EXPECT_TRUE(window->document()->state().empty());
  EXPECT_EQ(history().count(), steps);
  EXPECT_TRUE(labelsDrawn().isEmpty());
}

TEST_F(DocumentTest, AnotherSeriesOfTheStudyKeepsTheDocumentAndListsWhatIsNotOnIt) {
  open("A");
  ui::StudyDocument* a = window->document();
  showCentralAxialSlice();
  placeRuler(onAxial(-40, 0), onAxial(30, 10));
  open("A2");  // the same patient and study, another Frame of Reference
  EXPECT_EQ(window->document(), a);
  ASSERT_EQ(tool().count(), 1);
  EXPECT_FALSE(tool().onSeries(0));
  QTableWidget* table = window->findChild<QTableWidget*>("measurementsTable");
  ASSERT_EQ(table->rowCount(), 1);
  EXPECT_EQ(table->item(0, 1)->text(), "not on this series");
  window->setDvrShown(false);
  window->renderAll();
  QApplication::processEvents();
  EXPECT_TRUE(labelsDrawn().isEmpty()) << "positions in another Frame of Reference are not drawn";
  EXPECT_TRUE(window->markupsOfSeries().lines.empty()) << "nor exported with this series";
  open("A");
  EXPECT_TRUE(tool().onSeries(0));
  EXPECT_EQ(window->markupsOfSeries().lines.size(), 1u);
}

TEST_F(DocumentTest, EveryPaneSaysWhoseStudyItIsUnlessPatientDetailsAreHidden) {
  open("A");
  const QString title = window->windowTitle();
  EXPECT_TRUE(title.contains("ALPHA, ANNA (ID A-001)")) << title.toStdString();
  EXPECT_TRUE(title.contains("A sphere"));
  for (auto plane : {render::PatientPlane::Axial, render::PatientPlane::Coronal, render::PatientPlane::Sagittal}) {
    const auto texts = window->mprView(plane)->annotations();
    EXPECT_NE(texts[0].find("ALPHA, ANNA"), std::string::npos);
    EXPECT_NE(texts[0].find("ID A-001"), std::string::npos);
    EXPECT_NE(texts[1].find("A sphere"), std::string::npos);
  }
  EXPECT_NE(window->dvrView()->annotations()[0].find("ALPHA, ANNA"), std::string::npos);
  EXPECT_TRUE(textsDrawn().contains("ID A-001"));

  QAction* hide = window->findChild<QAction*>("hidePatientAction");
  ASSERT_NE(hide, nullptr);
  hide->setChecked(true);
  window->renderAll();
  QApplication::processEvents();
  EXPECT_FALSE(window->windowTitle().contains("ALPHA"));
  EXPECT_FALSE(window->windowTitle().contains("A-001"));
  const QString drawn = textsDrawn();
  EXPECT_FALSE(drawn.contains("ALPHA")) << drawn.toStdString();
  EXPECT_FALSE(drawn.contains("A-001")) << drawn.toStdString();
  EXPECT_TRUE(drawn.contains("A sphere")) << "the series stays named";
  saveArtifact("document_patient_hidden");
  hide->setChecked(false);
  EXPECT_TRUE(window->windowTitle().contains("ALPHA, ANNA"));
  saveArtifact("document_patient_shown");
}

// Names from headers are untrusted: control characters and invalid UTF-8 are shown as visible
// escapes in the title and every pane, never passed on raw (an ESC could not move anything in a
// Qt label, but a bidirectional override would reorder what the reader sees).
TEST_F(DocumentTest, HostileNamesInTheHeadersAreShownEscaped) {
  phantom::SeriesOptions o = studytest::seriesOf("EVIL\x1b[2J\xff^NAME\xe2\x80\xae", "ID\r\x07", "1.2.826.0.1.3680043.9.7781.9",
                                                 "1.2.826.0.1.3680043.9.7781.9.1", "desc\x9b");
  phantom::writeSeries(wstest::sphereVoxels(), o, (tmp_.path() + "/hostile").toStdString());
  bool opened = false;
  QObject scope;
  QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
  window->openFolder(tmp_.path() + "/hostile");
  ASSERT_TRUE(wstest::waitFor([&] { return opened; }, 60000));
  window->renderAll();
  const QString shown = window->windowTitle() + "\n" + textsDrawn();
  for (const QChar c : shown) {
    const ushort u = c.unicode();
    EXPECT_FALSE(u < 0x20 && u != '\n') << "a raw control character " << u;
    EXPECT_FALSE(u >= 0x7f && u < 0xa0) << "a raw C1 control " << u;
    EXPECT_FALSE(u >= 0x202a && u <= 0x202e) << "a bidirectional override";
  }
  EXPECT_TRUE(window->windowTitle().contains("EVIL\\x1b[2J\\xff, NAME\\u202e")) << window->windowTitle().toStdString();
  EXPECT_TRUE(window->windowTitle().contains("ID\\x0d\\x07")) << window->windowTitle().toStdString();
}

TEST_F(DocumentTest, AMeasurementReportBecomesMeasurementsAndOneOfAnotherPatientIsRefused) {
  open("A");
  const Vec3 c = wstest::kSphere.centreLps;
  const std::array<double, 3> pick{c.x + 1.25, c.y - 3.5, c.z + 7.75}, a{c.x - 10, c.y, c.z}, b{c.x + 12.5, c.y + 4, c.z - 2};
  const QString report = tmp_.path() + "/report.dcm";
  pacs::writeMeasurementReport(window->series()->data.volume->sourceFile, {{{pick, "wysiwyp", "centre"}}, {{a, b}}},
                               report.toStdString());
  const int steps = history().count();
  ASSERT_TRUE(window->openMeasurementReport(report));
  EXPECT_EQ(history().count(), steps + 1) << "one step";
  const DocumentState& s = document().state();
  ASSERT_EQ(s.picks.size(), 1u);
  ASSERT_EQ(s.lines.size(), 1u);
  // The report's coordinates, exactly (SCOORD3D holds them as 32-bit floats).
  EXPECT_EQ(s.picks[0].positionLps.x, double(float(pick[0])));
  EXPECT_EQ(s.picks[0].positionLps.z, double(float(pick[2])));
  EXPECT_EQ(s.lines[0].pointsLps[1].y, double(float(b[1])));
  EXPECT_EQ(s.lines[0].frameOfReferenceUid, studytest::kFrameA);
  // The same report again (opened twice, or retrieved again with the study): nothing twice.
  ASSERT_TRUE(window->openMeasurementReport(report));
  EXPECT_EQ(document().state().picks.size(), 1u);
  EXPECT_EQ(document().state().lines.size(), 1u);
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("2 already in the study"))
      << window->statusBar()->currentMessage().toStdString();
  window->setDvrShown(false);
  window->renderAll();
  QApplication::processEvents();
  EXPECT_EQ(tool().count(), 1);

  open("B");
  EXPECT_FALSE(window->openMeasurementReport(report));
  QMessageBox* box = visibleBox("reportRefusedDialog");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->text().contains("A-001") && box->text().contains("B-002")) << box->text().toStdString();
  EXPECT_TRUE(document().state().lines.empty());
}

}  // namespace
