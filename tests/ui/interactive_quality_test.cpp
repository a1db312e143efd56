// Interaction at full speed (issue 24): while a transfer function or window/level is edited
// the 3D view draws at VTK's interactive level of detail, and after the input stops it draws
// what a fresh pipeline draws still (the truth: a new mapper that never saw the edit); the
// busy cursor is on while the window waits and off after, on error paths too.
#include <QApplication>
#include <QColorDialog>
#include <QComboBox>
#include <QCursor>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkCallbackCommand.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeCollection.h>

#include "render/slice_plane.h"
#include "render/view_slice.h"
#include "tests/ui/mpr_test_support.h"
#include "tests/ui/workstation_fixture.h"
#include "ui/cuts/cut_tools.h"
#include "ui/rendering/tf_editor.h"
#include "ui/segment/segment_tool.h"
#include "ui/views/mpr_view.h"

namespace {

using wstest::waitFor;

vtkVolume* dvrVolume(ui::DvrView& view) {
  vtkVolumeCollection* volumes = view.renderer()->GetVolumes();
  volumes->InitTraversal();
  return volumes->GetNextVolume();
}

vtkFixedPointVolumeRayCastMapper* cpuMapper(ui::DvrView& view) {
  vtkVolume* v = dvrVolume(view);
  return v ? vtkFixedPointVolumeRayCastMapper::SafeDownCast(v->GetMapper()) : nullptr;
}

// What VTK's CPU ray caster reads to draw coarsely: its automatic sample distances on, and a
// render-time budget under one second (which makes it sample at InteractiveSampleDistance).
bool interactiveQuality(ui::DvrView& view) {
  vtkFixedPointVolumeRayCastMapper* m = cpuMapper(view);
  return m && m->GetAutoAdjustSampleDistances() && dvrVolume(view)->GetAllocatedRenderTime() < 1.0;
}

int maxChannelDifference(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return 256;
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  int worst = 0;
  for (int j = 0; j < x.height(); ++j)
    for (int i = 0; i < x.width(); ++i) {
      const QRgb p = x.pixel(i, j), q = y.pixel(i, j);
      worst = std::max({worst, std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)), std::abs(qBlue(p) - qBlue(q))});
    }
  return worst;
}

// A shaded, fairly opaque sphere, so that a coarse frame differs visibly from the still one.
picking::TransferFunction opaqueShadedTf() {
  picking::TransferFunction tf;
  tf.name = "test-opaque";
  tf.scalarOpacity.points = {{-1000, 0.0}, {200, 0.0}, {500, 0.5}, {3000, 0.5}};
  tf.color = {{-1000, 0.2, 0.2, 0.2}, {500, 1.0, 0.8, 0.6}, {3000, 1, 1, 1}};
  tf.opacityUnitDistanceMm = 1.0;
  tf.shade = true;
  return tf;
}

// The override cursor's shape whenever the 3D view's render window starts a frame.
struct CursorDuringRenders {
  std::vector<int> shapes;  // -1: no override cursor
  vtkSmartPointer<vtkCallbackCommand> command = vtkSmartPointer<vtkCallbackCommand>::New();
  vtkRenderWindow* window = nullptr;
  unsigned long tag = 0;
  explicit CursorDuringRenders(vtkRenderWindow* w) : window(w) {
    command->SetClientData(&shapes);
    command->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
      const QCursor* c = QApplication::overrideCursor();
      static_cast<std::vector<int>*>(data)->push_back(c ? static_cast<int>(c->shape()) : -1);
    });
    tag = window->AddObserver(vtkCommand::StartEvent, command);
  }
  ~CursorDuringRenders() { window->RemoveObserver(tag); }
  CursorDuringRenders(const CursorDuringRenders&) = delete;
  CursorDuringRenders& operator=(const CursorDuringRenders&) = delete;
};

class InteractiveQualityTest : public wstest::WorkstationTest {
 protected:
  void openOnTheCpuRayCaster() {
    openSphereSeries();
    auto* box = window->findChild<QComboBox*>("rendererBox");
    ASSERT_NE(box, nullptr);
    box->setCurrentIndex(2);  // the CPU ray caster, whatever the machine's OpenGL
    ASSERT_EQ(window->series()->scene.renderer, picking::Renderer::Cpu);
    window->setTransferFunction(opaqueShadedTf());
    // A budget of 1 ms a frame: VTK's automatic image sample distance goes to its coarsest
    // (4 px), so the interactive frame is unmistakable; the still frame does not read it.
    window->dvrView()->vtkWidget()->renderWindow()->GetInteractor()->SetDesiredUpdateRate(1000.0);
    QApplication::processEvents();
  }
  ui::DvrView& dvr() { return *window->dvrView(); }
  // The truth: the scene as it is now drawn by a new pipeline (a new mapper, still), with the
  // slice where it was (its W/L stays with the view's slice).
  QImage freshStillFrame() {
    const bool sliceShown = dvr().slice().shown();
    const render::SlicePlane plane = dvr().slice().plane();
    // Not owning: the window keeps the series. The camera is the default one, which no test moves.
    dvr().setSeries(std::shared_ptr<const ui::OpenSeries>(window->series(), [](const ui::OpenSeries*) {}));
    if (sliceShown) dvr().showSlice(plane);
    return dvr().vtkWidget()->grabFramebuffer();
  }
};

TEST_F(InteractiveQualityTest, OpacityDragDrawsCoarselyThenRefinesToTheStillFrame) {
  openOnTheCpuRayCaster();
  auto* editor = window->findChild<ui::TfEditor*>();
  ASSERT_NE(editor, nullptr);
  ASSERT_FALSE(interactiveQuality(dvr())) << "the still frame must not be adjusted";
  const QPoint grab = editor->opacityPointAt(2).toPoint();  // (500 HU, 0.5)
  QTest::mousePress(editor, Qt::LeftButton, Qt::NoModifier, grab);
  for (int k = 1; k <= 4; ++k) {
    const QPointF at(grab + QPoint(0, -4 * k));
    QMouseEvent move(QEvent::MouseMove, at, editor->mapToGlobal(at.toPoint()), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(editor, &move);
    ASSERT_TRUE(interactiveQuality(dvr())) << "move " << k << " was drawn at full quality";
  }
  EXPECT_GT(cpuMapper(dvr())->GetImageSampleDistance(), 1.0f) << "VTK did not coarsen the image";
  ASSERT_GT(window->series()->scene.tf.scalarOpacity.points[2][1], 0.5) << "the drag did not edit the opacity";
  const QImage coarse = dvr().vtkWidget()->grabFramebuffer();
  // The mouse rests, the button still down: the refine timer draws the still frame.
  ASSERT_TRUE(waitFor([&] { return !interactiveQuality(dvr()); }, 5000)) << "left coarse after the input stopped";
  const QImage refined = dvr().vtkWidget()->grabFramebuffer();
  QTest::mouseRelease(editor, Qt::LeftButton, Qt::NoModifier, grab + QPoint(0, -16));
  EXPECT_FALSE(interactiveQuality(dvr()));
  const QImage truth = freshStillFrame();
  const QString dir = QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts";
  QDir().mkpath(dir);
  coarse.save(dir + "/tf_drag_coarse.png");
  refined.save(dir + "/tf_drag_refined.png");
  EXPECT_LE(maxChannelDifference(refined, truth), 1) << "the refined frame is not the still frame";
  EXPECT_GT(maxChannelDifference(coarse, truth), 8) << "the drag frame was not coarse, so the check above proves nothing";
}

// A colour stop dragged along the strip, and a colour previewed in the stop's dialog: both
// drawn coarsely while they go on, then the still frame.
TEST_F(InteractiveQualityTest, ColourStopDragAndColourPreviewDrawCoarselyThenRefine) {
  openOnTheCpuRayCaster();
  auto* editor = window->findChild<ui::TfEditor*>();
  ASSERT_NE(editor, nullptr);
  const auto& colour = window->series()->scene.tf.color;
  ASSERT_GE(colour.size(), 2u);
  const QRectF strip = editor->colourStripRect();
  const QPoint grab(int(std::lround(editor->xOfValue(colour[1][0]))), int(strip.center().y()));
  ASSERT_EQ(editor->colourStopNear(grab), 1);
  QTest::mousePress(editor, Qt::LeftButton, Qt::NoModifier, grab);
  for (int k = 1; k <= 4; ++k) {
    const QPointF at(grab + QPoint(-(QApplication::startDragDistance() + 4) * k, 0));
    QMouseEvent move(QEvent::MouseMove, at, editor->mapToGlobal(at.toPoint()), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(editor, &move);
    ASSERT_TRUE(interactiveQuality(dvr())) << "move " << k << " of the colour stop was drawn at full quality";
  }
  const QImage coarse = dvr().vtkWidget()->grabFramebuffer();
  ASSERT_LT(window->series()->scene.tf.color[1][0], 500) << "the drag did not move the stop";
  QTest::mouseRelease(editor, Qt::LeftButton, Qt::NoModifier, grab);
  EXPECT_FALSE(interactiveQuality(dvr())) << "the release draws the still frame";
  const QImage truth = freshStillFrame();
  EXPECT_LE(maxChannelDifference(dvr().vtkWidget()->grabFramebuffer(), truth), 1);
  EXPECT_GT(maxChannelDifference(coarse, truth), 8) << "the drag frame was not coarse";

  // A click on the stop: its dialog; choosing a colour previews it coarsely until it rests.
  QTest::mouseClick(editor, Qt::LeftButton, Qt::NoModifier, QPoint(int(std::lround(editor->xOfValue(colour[1][0]))),
                                                                   int(strip.center().y())));
  auto* dialog = editor->findChild<QColorDialog*>("tfColourDialog");
  ASSERT_NE(dialog, nullptr);
  dialog->setCurrentColor(QColor(20, 220, 40));
  EXPECT_TRUE(interactiveQuality(dvr())) << "the colour preview was drawn at full quality";
  EXPECT_DOUBLE_EQ(window->series()->scene.tf.color[1][2], QColor(20, 220, 40).greenF()) << "no preview in the scene";
  ASSERT_TRUE(waitFor([&] { return !interactiveQuality(dvr()); }, 5000)) << "left coarse while the dialog rests";
  dialog->accept();
  QApplication::processEvents();
  EXPECT_FALSE(interactiveQuality(dvr()));
  EXPECT_LE(maxChannelDifference(dvr().vtkWidget()->grabFramebuffer(), freshStillFrame()), 1);
}

TEST_F(InteractiveQualityTest, WindowLevelDragWithTheSliceShownRefinesToo) {
  openOnTheCpuRayCaster();
  click(dvrCentre());  // a slice through the sphere, drawn in the 3D view with the panes' W/L
  ASSERT_TRUE(dvr().slice().shown());
  ASSERT_FALSE(interactiveQuality(dvr()));
  ui::MprView& axial = *window->mprView(render::PatientPlane::Axial);
  const QPoint c(axial.vtkWidget()->width() / 2, axial.vtkWidget()->height() / 2);
  mprtest::sendMouse(axial, QEvent::MouseButtonPress, c, Qt::LeftButton, Qt::LeftButton);
  mprtest::sendMouse(axial, QEvent::MouseMove, c + QPoint(40, 25), Qt::NoButton, Qt::LeftButton);
  EXPECT_TRUE(interactiveQuality(dvr())) << "the W/L drag drew the 3D view at full quality";
  ASSERT_TRUE(waitFor([&] { return !interactiveQuality(dvr()); }, 5000)) << "left coarse after the W/L drag";
  mprtest::sendMouse(axial, QEvent::MouseButtonRelease, c + QPoint(40, 25), Qt::LeftButton, Qt::NoButton);
  const QImage refined = dvr().vtkWidget()->grabFramebuffer();
  EXPECT_LE(maxChannelDifference(refined, freshStillFrame()), 1) << "the refined frame is not the still frame";
}

TEST_F(InteractiveQualityTest, TheWaitCursorIsOnWhileTheViewRebuildsAndOffAfter) {
  openSphereSeries();
  ASSERT_EQ(QApplication::overrideCursor(), nullptr) << "left on after loading";
  CursorDuringRenders during(dvr().vtkWidget()->renderWindow());
  // The renderer swapped (a new mapper: its tables and gradients) and shading on (gradients).
  window->findChild<QComboBox*>("rendererBox")->setCurrentIndex(1);
  window->findChild<QComboBox*>("rendererBox")->setCurrentIndex(2);
  window->setTransferFunction(opaqueShadedTf());
  ASSERT_GE(during.shapes.size(), 3u);
  for (int shape : during.shapes) EXPECT_EQ(shape, Qt::WaitCursor) << "a recomputing render without the wait cursor";
  EXPECT_EQ(QApplication::overrideCursor(), nullptr) << "not restored after the change";
  // An opacity drag renders every move and must not flicker the cursor.
  during.shapes.clear();
  auto* editor = window->findChild<ui::TfEditor*>();
  const QPoint grab = editor->opacityPointAt(2).toPoint();
  QTest::mousePress(editor, Qt::LeftButton, Qt::NoModifier, grab);
  QMouseEvent move(QEvent::MouseMove, QPointF(grab + QPoint(0, -5)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(editor, &move);
  QTest::mouseRelease(editor, Qt::LeftButton, Qt::NoModifier, grab + QPoint(0, -5));
  ASSERT_FALSE(during.shapes.empty());
  for (int shape : during.shapes) EXPECT_EQ(shape, -1);
}

TEST_F(InteractiveQualityTest, SegmentGrowAndSurfacesWaitUnderTheCursorAndRestoreItOnErrors) {
  openSphereSeries();
  int shapeDuringGrow = -2;
  QObject scope;
  QObject::connect(window->segmentTool(), &ui::SegmentTool::segmentsChanged, &scope, [&] {
    const QCursor* c = QApplication::overrideCursor();
    shapeDuringGrow = c ? c->shape() : -1;
  });
  ASSERT_TRUE(window->segmentTool()->growAtSeed(wstest::kSphere.centreLps));
  // The worker grows, the window answers: the busy cursor; the commit (its surface drawn) is
  // the GUI thread's work: the wait cursor.
  ASSERT_NE(QApplication::overrideCursor(), nullptr);
  EXPECT_EQ(QApplication::overrideCursor()->shape(), Qt::BusyCursor);
  ASSERT_TRUE(wstest::waitForSegmentEdit(*window));
  EXPECT_EQ(shapeDuringGrow, Qt::WaitCursor);
  EXPECT_EQ(QApplication::overrideCursor(), nullptr);
  // A seed outside the volume and a surface file that is not a mesh: refused, cursor restored.
  EXPECT_FALSE(window->segmentTool()->growAtSeed(wstest::kSphere.centreLps + core::Vec3{500, 0, 0}));
  EXPECT_EQ(QApplication::overrideCursor(), nullptr);
  QTemporaryDir dir;
  QFile bad(dir.path() + "/bad.stl");
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write("solid nothing\nthis is not a facet\n");
  bad.close();
  int shapeDuringSurface = -2;
  QObject::connect(window->cutTools(), &ui::CutTools::message, &scope, [&] {
    const QCursor* c = QApplication::overrideCursor();
    shapeDuringSurface = c ? c->shape() : -1;
  });
  EXPECT_FALSE(window->cutTools()->openSurface(bad.fileName()));
  EXPECT_EQ(shapeDuringSurface, Qt::WaitCursor) << "the refusal was not said during the wait";
  EXPECT_EQ(QApplication::overrideCursor(), nullptr) << "an error left the wait cursor on";
}

TEST_F(InteractiveQualityTest, LoadingShowsTheBusyCursorUntilItEndsWellOrBadly) {
  ASSERT_FALSE(wstest::sphereSeriesFolder().isEmpty());
  bool opened = false;
  QString failure;
  QObject scope;
  QObject::connect(window.get(), &ui::MainWindow::seriesOpened, &scope, [&] { opened = true; });
  QObject::connect(window.get(), &ui::MainWindow::loadFailed, &scope, [&](const QString& m) { failure = m + " "; });
  window->openFolder(wstest::sphereSeriesFolder());
  ASSERT_TRUE(window->loading());
  ASSERT_NE(QApplication::overrideCursor(), nullptr);
  EXPECT_EQ(QApplication::overrideCursor()->shape(), Qt::BusyCursor);
  ASSERT_TRUE(waitFor([&] { return opened || !failure.isEmpty(); }, 60000));
  ASSERT_TRUE(failure.isEmpty()) << failure.toStdString();
  EXPECT_EQ(QApplication::overrideCursor(), nullptr) << "still busy after the series opened";
  // A folder whose only file is no DICOM: the load fails, and the cursor is back.
  QTemporaryDir dir;
  QFile junk(dir.path() + "/junk.dcm");
  ASSERT_TRUE(junk.open(QIODevice::WriteOnly));
  junk.write("not a DICOM file at all");
  junk.close();
  failure.clear();
  window->openFolder(dir.path());
  ASSERT_TRUE(waitFor([&] { return !failure.isEmpty(); }, 60000)) << "the junk folder did not fail";
  EXPECT_EQ(QApplication::overrideCursor(), nullptr) << "a failed load left the busy cursor on";
}

}  // namespace
