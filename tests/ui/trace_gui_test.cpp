// Trace mode, the curve and the curved-MPR dock in the real window (issue 15, docs/trace.md):
// a stroke of mouse moves over a tortuous vessel through the real DvrView gives a curve near
// the analytic centreline and exactly what sightline-cli trace gives for the same rays; a
// control-point drag in an MPR pane moves the curve and the CPR follows; the CPR of a straight
// tube is centred on its middle column and the cross-section measures the tube's diameter;
// curve files round-trip and a bad one changes nothing; a stroke over nothing makes no curve;
// Shift+left inserts a point on a segment or extends an end, a right-click removes a point
// (never below two), each checked against the analytic length of the edited polyline.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QSlider>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMessageBox>
#include <QMouseEvent>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "markups/curve_markup.h"
#include "markups/markups_file.h"
#include "phantom/centreline.h"
#include "phantom/dicom_writer.h"
#include "phantom/voxelize.h"
#include "tests/picking/trace_fixture.h"
#include "tests/support/cli_run.h"
#include "tests/ui/workstation_fixture.h"
#include "ui/trace/cpr_view.h"
#include "ui/trace/curve_editor.h"
#include "ui/trace/trace_tool.h"
#include "ui/views/mpr_view.h"
#include "ui/views/pane_grab.h"

namespace {

using core::Vec3;

// A tortuous 2 mm vessel on the left and a straight 3 mm tube on the right, 300 HU in 0.
const phantom::Centreline kVessel = phantom::tortuous({-22, 0, -30}, {-18, 0, 30}, 6, 3, 0, 1);
const Vec3 kTubeStart{14, 0, -32}, kTubeEnd{26, 0, 32};
constexpr double kTubeRadius = 3.0;
constexpr double kVoxel = 0.8;  // the finest spacing (0.8 x 0.8 x 1.0 mm)

core::Grid phantomGrid() {
  core::Grid g;
  g.spacingMm = {0.8, 0.8, 1.0};
  g.dims = {90, 30, 76};
  g.originLps = {-36, -0.5 * 0.8 * 29, -37.5};
  return g;
}

QString seriesFolder() {
  static QTemporaryDir dir;
  static const QString folder = [] {
    phantom::Phantom p;
    p.backgroundValue = 0;
    phantom::addTube(p, kVessel, 2.0, 300, "vessel");
    phantom::addTube(p, phantom::polylineCentreline({kTubeStart, kTubeEnd}), kTubeRadius, 300, "tube", 0, 1, 4);
    phantom::VoxelizeOptions vo;
    vo.supersample = 2;
    phantom::SeriesOptions so;
    so.seriesDescription = "Trace phantom";
    phantom::writeSeries(phantom::voxelize(p, phantomGrid(), vo), so, (dir.path() + "/trace").toStdString());
    return dir.path() + "/trace";
  }();
  return folder;
}

// The vessel fairly opaque, the background empty (the headless trace tests' angio-like TF).
picking::TransferFunction vesselTf() {
  picking::TransferFunction tf;
  tf.name = "test-vessels";
  tf.scalarOpacity.points = {{0, 0}, {60, 0}, {110, 0.1}, {200, 0.1}, {260, 0.45}, {400, 0.45}};
  tf.color = {{0, 1, 0.3, 0.2}, {400, 1, 0.9, 0.8}};
  return tf;
}

// One window for the suite (loading the series is most of a test's time); each test starts
// from no curve, the tool off, the CPR at 0 degrees straightened and the camera reset.
class TraceGuiTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!testsupport::haveDisplay()) return;
    shared = new ui::MainWindow;
    shared->resize(1200, 800);
    shared->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(shared));
    bool opened = false;
    QObject scope;
    QObject::connect(shared, &ui::MainWindow::seriesOpened, &scope, [&opened] { opened = true; });
    shared->openFolder(seriesFolder());
    ASSERT_TRUE(wstest::waitFor([&] { return opened; }, 60000)) << "loading timed out";
    shared->setTransferFunction(vesselTf());
    QApplication::processEvents();
  }
  static void TearDownTestSuite() {
    delete shared;
    shared = nullptr;
  }
  void SetUp() override {
    SIGHTLINE_REQUIRE_DISPLAY();
    ASSERT_NE(shared, nullptr);
    ASSERT_NE(shared->series(), nullptr) << "the series did not open";
    window = shared;
    window->curveEditor()->clear();
    window->traceTool()->toolAction()->setChecked(false);
    window->findChild<QSlider*>("cprRotation")->setValue(0);
    window->findChild<QComboBox*>("cprMode")->setCurrentIndex(0);
    window->dvrView()->resetCamera();
    window->renderAll();
  }

  // Logical widget position of an LPS point through a pane's renderer.
  static QPointF toWidget(QVTKOpenGLNativeWidget* w, vtkRenderer* r, const Vec3& p) {
    r->SetWorldPoint(p.x, p.y, p.z, 1);
    r->WorldToDisplay();
    const double* d = r->GetDisplayPoint();
    const double dpr = w->devicePixelRatioF();
    return {d[0] / dpr, w->height() - d[1] / dpr};
  }
  void send(QWidget* w, QEvent::Type type, const QPointF& pos, Qt::MouseButtons buttons, Qt::KeyboardModifiers mods) {
    QMouseEvent e(type, pos, type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, mods);
    QApplication::sendEvent(w, &e);
  }
  // A press (the button held), moves and release of one button, as a hand does it.
  void sendButton(QWidget* w, QEvent::Type type, const QPointF& pos, Qt::MouseButton button, Qt::KeyboardModifiers mods) {
    const Qt::MouseButtons held = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::MouseButtons(button);
    QMouseEvent e(type, pos, type == QEvent::MouseMove ? Qt::NoButton : button, held, mods);
    QApplication::sendEvent(w, &e);
  }
  void clickAt(QWidget* w, const QPointF& pos, Qt::MouseButton button, Qt::KeyboardModifiers mods) {
    sendButton(w, QEvent::MouseButtonPress, pos, button, mods);
    sendButton(w, QEvent::MouseButtonRelease, pos, button, mods);
    QApplication::processEvents();
  }
  // The coronal pane at y = 0, the plane the tube's axis lies in, unzoomed.
  ui::MprView& coronalThroughTube() {
    ui::MprView& coronal = *window->mprView(render::PatientPlane::Coronal);
    coronal.resetView();
    coronal.setCrosshair({20, 0, 0});
    QApplication::processEvents();
    return coronal;
  }
  static double mmPerPixel(const ui::MprView& pane) {
    return core::norm(pane.widgetToLps({101, 100}) - pane.widgetToLps({100, 100}));
  }
  // Distance of p from segment ab and the parameter of its foot along it.
  static double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b, double* t) {
    *t = dot(p - a, b - a) / dot(b - a, b - a);
    return core::norm(a + std::clamp(*t, 0.0, 1.0) * (b - a) - p);
  }
  // A Ctrl+left-drag through the DVR along these LPS points.
  void strokeThrough(const std::vector<Vec3>& points) {
    QVTKOpenGLNativeWidget* w = window->dvrView()->vtkWidget();
    vtkRenderer* r = window->dvrView()->renderer();
    send(w, QEvent::MouseButtonPress, toWidget(w, r, points.front()), Qt::LeftButton, Qt::ControlModifier);
    for (size_t i = 1; i < points.size(); ++i)
      send(w, QEvent::MouseMove, toWidget(w, r, points[i]), Qt::LeftButton, Qt::ControlModifier);
    send(w, QEvent::MouseButtonRelease, toWidget(w, r, points.back()), Qt::NoButton, Qt::ControlModifier);
    QApplication::processEvents();
  }
  // The vessel's centreline as a hand follows it on screen: ~1 mm sideways wobble.
  std::vector<Vec3> vesselStroke(int n) {
    const Vec3 view = window->dvrView()->viewDirection();
    std::vector<Vec3> out;
    for (const picking::Ray& ray : picking_test::strokeAlong(kVessel, view, 0.03, 0.97, n))
      out.push_back(ray.originLps + 300.0 * ray.direction);
    return out;
  }
  void saveArtifact(const QString& name) {
    const QString dir = QString(SIGHTLINE_BINARY_DIR) + "/tests/ui/artifacts";
    QDir().mkpath(dir);
    QString error;
    EXPECT_TRUE(window->saveScreenshot(dir + "/" + name + ".png", &error)) << error.toStdString();
  }
  void setStraightTubeCurve(bool withMiddle = false) {  // its axis, 4 mm in from the tube's ends
    const Vec3 d = core::normalized(kTubeEnd - kTubeStart), a = kTubeStart + 4.0 * d, b = kTubeEnd - 4.0 * d;
    if (withMiddle) window->curveEditor()->setControlPoints({a, 0.5 * (a + b), b});
    else window->curveEditor()->setControlPoints({a, b});
    QApplication::processEvents();
  }
  // "min 5.9 mm, max 6.1 mm; area 28.3" from the cross-section text.
  static bool same(const picking::Polyline& a, const picking::Polyline& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
    return true;
  }
  static double number(const QString& text, const QString& key) {
    const QRegularExpressionMatch m = QRegularExpression(key + " ([0-9.]+)").match(text);
    return m.hasMatch() ? m.captured(1).toDouble() : NAN;
  }

  static ui::MainWindow* shared;
  ui::MainWindow* window = nullptr;
};
ui::MainWindow* TraceGuiTest::shared = nullptr;

TEST_F(TraceGuiTest, StrokeThroughTheDvrTracesTheVesselAsTheCliDoes) {
  // sightline-cli trace simulates the GPU ray caster from the ray origin (its rays file has no
  // near plane for the CPU ray caster's grid; docs/ui.md, "Not done"): the same renderer here.
  auto* rendererBox = window->findChild<QComboBox*>("rendererBox");
  ASSERT_NE(rendererBox, nullptr);
  rendererBox->setCurrentIndex(1);  // GPU ray caster
  struct Restore {
    QComboBox* box;
    ~Restore() { box->setCurrentIndex(0); }  // Auto
  } restore{rendererBox};
  const std::vector<Vec3> stroke = vesselStroke(160);
  strokeThrough(stroke);
  ui::TraceTool& tool = *window->traceTool();
  ASSERT_EQ(tool.rays().size(), stroke.size());
  ASSERT_FALSE(tool.curve().empty()) << picking::traceStatusText(tool.status());
  EXPECT_NE(tool.status(), picking::TraceStatus::Ended);
  double worst = 0, sum = 0;
  for (const Vec3& p : tool.curve()) {
    const double d = phantom::distanceToCentreline(kVessel, p);
    worst = std::max(worst, d);
    sum += d;
  }
  EXPECT_LT(worst, 2 * kVoxel) << "the traced curve leaves the vessel's centreline";
  EXPECT_LT(sum / tool.curve().size(), kVoxel);
  EXPECT_GT(picking::arcLength(tool.curve()), 0.85 * kVessel.lengthMm);
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("moves on the structure"))
      << window->statusBar()->currentMessage().toStdString();
  // The curve the window keeps: control points on the traced curve, every 5 mm.
  ASSERT_TRUE(window->curveEditor()->hasCurve());
  for (const Vec3& p : window->curveEditor()->controlPoints())
    EXPECT_LT(phantom::distanceToCentreline(kVessel, p), 2 * kVoxel);
  EXPECT_TRUE(window->cprView()->hasCurve());

  // sightline-cli trace with the same rays and the window's TF: the same points and curve.
  QTemporaryDir dir;
  QString error;
  ASSERT_TRUE(window->saveTransferFunction(dir.path() + "/tf.json", &error)) << error.toStdString();
  QJsonArray rays;
  for (const picking::Ray& r : tool.rays())
    rays.append(QJsonObject{{"origin", QJsonArray{r.originLps.x, r.originLps.y, r.originLps.z}},
                            {"direction", QJsonArray{r.direction.x, r.direction.y, r.direction.z}}});
  {
    std::ofstream f((dir.path() + "/rays.json").toStdString());
    f << QJsonDocument(QJsonObject{{"rays", rays}}).toJson().toStdString();
  }
  const testsupport::ProcessResult cli = testsupport::runCli(
      {"trace", seriesFolder().toStdString(), "--rays", (dir.path() + "/rays.json").toStdString(), "--tf",
       (dir.path() + "/tf.json").toStdString(), "--json"});
  ASSERT_TRUE(testsupport::exitedInTime(cli));
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(cli.out)).object();
  const QJsonArray points = o.value("points").toArray(), curve = o.value("curve").toArray();
  ASSERT_EQ(points.size(), static_cast<int>(tool.points().size()));
  for (int i = 0; i < points.size(); ++i) {
    ASSERT_EQ(points[i].isNull(), !tool.points()[i].has_value()) << "ray " << i;
    if (points[i].isNull()) continue;
    const QJsonArray a = points[i].toArray();
    EXPECT_LT(core::norm(Vec3{a[0].toDouble(), a[1].toDouble(), a[2].toDouble()} - *tool.points()[i]), 1e-6) << i;
  }
  ASSERT_EQ(curve.size(), static_cast<int>(tool.curve().size()));
  for (int i = 0; i < curve.size(); ++i) {
    const QJsonArray a = curve[i].toArray();
    EXPECT_LT(core::norm(Vec3{a[0].toDouble(), a[1].toDouble(), a[2].toDouble()} - tool.curve()[i]), 1e-6) << i;
  }
  saveArtifact("trace_stroke");
}

TEST_F(TraceGuiTest, WithTheToolOnAPlainDragTracesAndDoesNotTurnTheCamera) {
  vtkCamera* camera = window->dvrView()->renderer()->GetActiveCamera();
  double before[3];
  camera->GetPosition(before);
  window->traceTool()->toolAction()->trigger();  // as the toolbar button or T
  ASSERT_TRUE(window->traceTool()->toolAction()->isChecked());
  QVTKOpenGLNativeWidget* w = window->dvrView()->vtkWidget();
  vtkRenderer* r = window->dvrView()->renderer();
  const std::vector<Vec3> stroke = vesselStroke(80);
  send(w, QEvent::MouseButtonPress, toWidget(w, r, stroke.front()), Qt::LeftButton, Qt::NoModifier);
  for (size_t i = 1; i < stroke.size(); ++i)
    send(w, QEvent::MouseMove, toWidget(w, r, stroke[i]), Qt::LeftButton, Qt::NoModifier);
  send(w, QEvent::MouseButtonRelease, toWidget(w, r, stroke.back()), Qt::NoButton, Qt::NoModifier);
  QApplication::processEvents();
  double after[3];
  camera->GetPosition(after);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(after[c], before[c]) << "the stroke rotated the camera";
  EXPECT_TRUE(window->curveEditor()->hasCurve());
  EXPECT_EQ(window->traceTool()->rays().size(), stroke.size());
}

TEST_F(TraceGuiTest, RotationSliderTurnsTheCprAboutTheCurve) {
  setStraightTubeCurve();
  const reformat::Image at0 = window->cprView()->cprImage();
  auto* slider = window->findChild<QSlider*>("cprRotation");
  ASSERT_NE(slider, nullptr);
  slider->setValue(180);
  // Half a turn about the curve mirrors every row across the middle column.
  const reformat::Image& at180 = window->cprView()->cprImage();
  ASSERT_EQ(at180.width, at0.width);
  ASSERT_EQ(at180.height, at0.height);
  double worst = 0;
  for (int y = 0; y < at0.height; ++y)
    for (int x = 0; x < at0.width; ++x) {
      const float a = at0.at(at0.width - 1 - x, y), b = at180.at(x, y);
      if (std::isnan(a) || std::isnan(b)) EXPECT_EQ(std::isnan(a), std::isnan(b));
      else worst = std::max(worst, double(std::abs(a - b)));
    }
  EXPECT_LT(worst, 1e-2) << "HU";
  // A straight curve has no bends: stretched equals straightened.
  slider->setValue(0);
  window->findChild<QComboBox*>("cprMode")->setCurrentIndex(1);
  const reformat::Image& stretched = window->cprView()->cprImage();
  ASSERT_EQ(stretched.values.size(), at0.values.size());
  worst = 0;
  for (size_t i = 0; i < at0.values.size(); ++i)
    if (std::isfinite(at0.values[i]) && std::isfinite(stretched.values[i]))
      worst = std::max(worst, double(std::abs(at0.values[i] - stretched.values[i])));
  EXPECT_LT(worst, 1e-2) << "HU";
}

TEST_F(TraceGuiTest, StrokeOverNothingVisibleSaysSoAndMakesNoCurve) {
  // Straight up between the two vessels: only the empty background.
  std::vector<Vec3> stroke;
  for (int i = 0; i < 60; ++i) stroke.push_back({-2, 0, -30.0 + i});
  strokeThrough(stroke);
  EXPECT_EQ(window->traceTool()->status(), picking::TraceStatus::NotStarted);
  EXPECT_TRUE(window->traceTool()->curve().empty());
  EXPECT_FALSE(window->curveEditor()->hasCurve());
  EXPECT_FALSE(window->cprView()->hasCurve());
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("nothing visible"))
      << window->statusBar()->currentMessage().toStdString();
}

TEST_F(TraceGuiTest, StraightTubeCprIsCentredAndTheCrossSectionMeasuresIt) {
  setStraightTubeCurve();
  const ui::CprView& cpr = *window->cprView();
  const reformat::Image& img = cpr.cprImage();
  ASSERT_GT(img.height, 10);
  const double len = core::norm(kTubeEnd - kTubeStart) - 8;
  EXPECT_NEAR(cpr.curveLengthMm(), len, 1e-9);
  EXPECT_NEAR((img.height - 1) * img.pixelYMm, len, img.pixelYMm);
  // Each row: the lumen's half-maximum edges (150 HU), interpolated between pixels.
  const double middle = 0.5 * (img.width - 1);
  for (int y = 0; y < img.height; ++y) {
    double left = NAN, right = NAN;
    for (int x = 1; x < img.width; ++x) {
      const double a = img.at(x - 1, y), b = img.at(x, y);
      if (a < 150 && b >= 150 && std::isnan(left)) left = x - 1 + (150 - a) / (b - a);
      if (a >= 150 && b < 150) right = x - 1 + (a - 150) / (a - b);
    }
    ASSERT_FALSE(std::isnan(left) || std::isnan(right)) << "row " << y << " shows no lumen";
    EXPECT_NEAR(0.5 * (left + right), middle, 0.5 * kVoxel / img.pixelXMm) << "row " << y;
    EXPECT_NEAR((right - left) * img.pixelXMm, 2 * kTubeRadius, kVoxel) << "row " << y;
  }
  // The cross-section text, as the user reads it, at three places along the tube.
  for (double s : {5.0, 0.5 * len, len - 5}) {
    window->cprView()->setPositionMm(s);
    const QString text = window->findChild<QLabel*>("crossSectionText")->text();
    EXPECT_NEAR(number(text, "min"), 2 * kTubeRadius, 0.5 * kVoxel + 0.05) << text.toStdString();
    EXPECT_NEAR(number(text, "max"), 2 * kTubeRadius, 0.5 * kVoxel + 0.05) << text.toStdString();
    const double r0 = kTubeRadius - 0.5 * kVoxel, r1 = kTubeRadius + 0.5 * kVoxel;
    const double area = number(text, "area");
    EXPECT_GT(area, M_PI * r0 * r0) << text.toStdString();
    EXPECT_LT(area, M_PI * r1 * r1) << text.toStdString();
  }
  saveArtifact("trace_cpr_straight_tube");
}

TEST_F(TraceGuiTest, DraggingAControlPointInMprMovesTheCurveAndTheCprFollows) {
  setStraightTubeCurve(true);  // the middle point is dragged in the coronal pane (y = 0)
  ui::CurveEditor& editor = *window->curveEditor();
  const picking::Polyline two = {editor.controlPoints().front(), editor.controlPoints().back()};
  ui::MprView& coronal = *window->mprView(render::PatientPlane::Coronal);
  coronal.setCrosshair({20, 0, 0});
  QApplication::processEvents();
  const int cprHeight = window->cprView()->cprImage().height;
  QVTKOpenGLNativeWidget* w = coronal.vtkWidget();
  const Vec3 from = editor.controlPoints()[1];
  const QPointF a = toWidget(w, coronal.renderer(), from);
  ASSERT_EQ(editor.controlPointAt(&coronal, a.toPoint()), 1);
  QSignalSpy changes(&editor, &ui::CurveEditor::curveChanged);
  const QPointF b = toWidget(w, coronal.renderer(), from + Vec3{-12, 0, 0});
  send(w, QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::NoModifier);
  for (int i = 1; i <= 6; ++i) send(w, QEvent::MouseMove, a + (b - a) * (i / 6.0), Qt::LeftButton, Qt::NoModifier);
  send(w, QEvent::MouseButtonRelease, b, Qt::NoButton, Qt::NoModifier);
  QApplication::processEvents();
  EXPECT_GE(changes.count(), 6);  // live: every move
  // The point is where the mouse let go, in the slice plane; the others stay.
  const Vec3 moved = editor.controlPoints()[1];
  EXPECT_LT(core::norm(moved - coronal.widgetToLps(b.toPoint())), 1e-9);
  EXPECT_NEAR(moved.y, 0, 1e-6);
  EXPECT_LT(core::norm(moved - (from + Vec3{-12, 0, 0})), 0.5);  // within a screen pixel or so
  EXPECT_TRUE(same({editor.controlPoints()[0], editor.controlPoints()[2]}, two)) << "the other points moved";
  // The CPR now runs along the bent curve: its length is the two segments'.
  const double len = core::norm(moved - two[0]) + core::norm(two[1] - moved);
  EXPECT_NEAR(window->cprView()->curveLengthMm(), len, 1e-9);
  const reformat::Image& img = window->cprView()->cprImage();
  EXPECT_GT(img.height, cprHeight);
  EXPECT_NEAR((img.height - 1) * img.pixelYMm, len, img.pixelYMm);
  // Where the bent curve leaves the tube, the middle column leaves the lumen.
  window->cprView()->setPositionMm(core::norm(moved - two[0]));
  EXPECT_LT(img.at(img.width / 2, static_cast<int>(core::norm(moved - two[0]) / img.pixelYMm)), 150);
  // A press away from every point is the pane's own (window/level), not a grab.
  EXPECT_EQ(editor.controlPointAt(&coronal, (a + QPointF(40, 40)).toPoint()), -1);
  saveArtifact("trace_drag_control_point");
}

TEST_F(TraceGuiTest, CurveFilesRoundTripAndABadFileChangesNothing) {
  setStraightTubeCurve();
  ui::CurveEditor& editor = *window->curveEditor();
  editor.setControlPoints({{14.1, 0.3, -27.7}, {20.123456789, -0.25, 0.1}, {25.9, 0.01, 27.9}});
  const picking::Polyline before = editor.controlPoints();
  QTemporaryDir dir;
  const QString path = dir.path() + "/curve.mrk.json";
  QString error;
  ASSERT_TRUE(window->saveCurve(path, &error)) << error.toStdString();
  // The file holds the curve as Slicer reads it (the markups reader, independently).
  EXPECT_TRUE(same(markups::readCurveMarkup(path.toStdString()).pointsLps, before));
  editor.clear();
  ASSERT_FALSE(editor.hasCurve());
  ASSERT_TRUE(window->openCurve(path));
  EXPECT_TRUE(same(editor.controlPoints(), before));
  EXPECT_TRUE(window->cprView()->hasCurve());

  const QString bad = dir.path() + "/bad.mrk.json";
  {
    std::ofstream f(bad.toStdString());
    f << R"({"markups": [{"type": "Curve", "coordinateSystem": "LPS", "controlPoints": [{"position": [1, 2, 3]}]}]})";
  }
  EXPECT_FALSE(window->openCurve(bad));
  auto* dialog = window->findChild<QMessageBox*>("curveErrorDialog");
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->isVisible());
  EXPECT_TRUE(dialog->text().contains("bad.mrk.json")) << dialog->text().toStdString();
  dialog->close();
  EXPECT_TRUE(same(editor.controlPoints(), before)) << "the bad file changed the curve";
  EXPECT_TRUE(window->cprView()->hasCurve());
}

// Across the tube's axis in the coronal plane (y = 0).
Vec3 acrossTube() {
  const Vec3 d = core::normalized(kTubeEnd - kTubeStart);
  return {d.z, 0, -d.x};
}

TEST_F(TraceGuiTest, ShiftPressOnASegmentInsertsAPointOnItThatDragsOnAtOnce) {
  setStraightTubeCurve(true);
  ui::CurveEditor& editor = *window->curveEditor();
  const picking::Polyline before = editor.controlPoints();
  ui::MprView& coronal = coronalThroughTube();
  QVTKOpenGLNativeWidget* w = coronal.vtkWidget();
  const double straight = window->cprView()->curveLengthMm();
  const double px = mmPerPixel(coronal);
  // Shift+press on the second segment, 40% along it, between its control points.
  const Vec3 onSegment = before[1] + 0.4 * (before[2] - before[1]);
  const QPointF a = toWidget(w, coronal.renderer(), onSegment);
  // Hovering says what a press would do: move a point, or (Shift) add one.
  sendButton(w, QEvent::MouseMove, toWidget(w, coronal.renderer(), before[1]), Qt::NoButton, Qt::NoModifier);
  EXPECT_EQ(w->cursor().shape(), Qt::SizeAllCursor);
  sendButton(w, QEvent::MouseMove, a, Qt::NoButton, Qt::ShiftModifier);
  EXPECT_EQ(w->cursor().shape(), Qt::CrossCursor);
  QSignalSpy changes(&editor, &ui::CurveEditor::curveChanged);
  sendButton(w, QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::ShiftModifier);
  ASSERT_EQ(editor.controlPoints().size(), 4u);
  EXPECT_EQ(changes.count(), 1);
  const Vec3 inserted = editor.controlPoints()[2];
  EXPECT_TRUE(same({editor.controlPoints()[0], editor.controlPoints()[1], editor.controlPoints()[3]}, before));
  double t = NAN;
  EXPECT_LT(segmentDistance(inserted, before[1], before[2], &t), 1e-6) << "not on the segment";
  EXPECT_GT(t, 0);
  EXPECT_LT(t, 1);
  EXPECT_LT(core::norm(inserted - onSegment), 2 * px) << "not where the press was";
  // A point on a straight segment does not change the curve: nor its CPR.
  EXPECT_NEAR(window->cprView()->curveLengthMm(), straight, 1e-6);
  saveArtifact("curve_point_inserted");

  // The same gesture drags the new point 8 mm across the tube.
  const double h = 8.0;
  const QPointF b = toWidget(w, coronal.renderer(), inserted + h * acrossTube());
  for (int i = 1; i <= 5; ++i) sendButton(w, QEvent::MouseMove, a + (b - a) * (i / 5.0), Qt::LeftButton, Qt::ShiftModifier);
  sendButton(w, QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::ShiftModifier);
  QApplication::processEvents();
  ASSERT_EQ(editor.controlPoints().size(), 4u);
  const Vec3 moved = editor.controlPoints()[2];
  EXPECT_LT(core::norm(moved - coronal.widgetToLps(b.toPoint())), 1e-9);
  EXPECT_NEAR(moved.y, 0, 1e-6);
  // The bent polyline: the segment's two parts become the hypotenuses of right triangles of
  // height h (to the pixel the mouse could hit), the other segment as it was.
  const double l = core::norm(before[2] - before[1]), f = t;
  const double analytic = core::norm(before[1] - before[0]) + std::hypot(f * l, h) + std::hypot((1 - f) * l, h);
  EXPECT_NEAR(window->cprView()->curveLengthMm(), analytic, 2 * px);
  EXPECT_NEAR(window->cprView()->curveLengthMm(),
              core::norm(before[1] - before[0]) + core::norm(moved - before[1]) + core::norm(before[2] - moved), 1e-9);
  EXPECT_TRUE(same({editor.controlPoints()[0], editor.controlPoints()[1], editor.controlPoints()[3]}, before));
}

TEST_F(TraceGuiTest, ShiftClickBeyondAnEndExtendsTheCurveThere) {
  setStraightTubeCurve();
  ui::CurveEditor& editor = *window->curveEditor();
  const picking::Polyline before = editor.controlPoints();
  ui::MprView& coronal = coronalThroughTube();
  QVTKOpenGLNativeWidget* w = coronal.vtkWidget();
  const double px = mmPerPixel(coronal);
  const Vec3 d = core::normalized(before[1] - before[0]);
  // Past the last point, a little off the axis as a hand clicks; then past the first.
  const QPointF end = toWidget(w, coronal.renderer(), before[1] + 6.0 * d + 1.0 * acrossTube());
  ASSERT_TRUE(w->rect().contains(end.toPoint()));
  clickAt(w, end, Qt::LeftButton, Qt::ShiftModifier);
  ASSERT_EQ(editor.controlPoints().size(), 3u);
  const Vec3 added = editor.controlPoints()[2];
  EXPECT_LT(core::norm(added - coronal.widgetToLps(end.toPoint())), 1e-9) << "not the slice point under the click";
  EXPECT_NEAR(added.y, 0, 1e-9);
  EXPECT_TRUE(same({editor.controlPoints()[0], editor.controlPoints()[1]}, before));
  const double grown = core::norm(added - before[1]);
  EXPECT_NEAR(grown, std::hypot(6.0, 1.0), 2 * px);
  EXPECT_NEAR(window->cprView()->curveLengthMm(), core::norm(before[1] - before[0]) + grown, 1e-9);

  const QPointF start = toWidget(w, coronal.renderer(), before[0] - 5.0 * d);
  clickAt(w, start, Qt::LeftButton, Qt::ShiftModifier);
  ASSERT_EQ(editor.controlPoints().size(), 4u);
  const Vec3 first = editor.controlPoints()[0];
  EXPECT_LT(core::norm(first - coronal.widgetToLps(start.toPoint())), 1e-9);
  EXPECT_NEAR(core::norm(first - before[0]), 5.0, 2 * px);
  EXPECT_NEAR(window->cprView()->curveLengthMm(), core::norm(before[0] - first) + core::norm(before[1] - before[0]) + grown,
              1e-9);
}

TEST_F(TraceGuiTest, RightClickRemovesAPointAndTheCurveKeepsTwo) {
  setStraightTubeCurve();
  ui::CurveEditor& editor = *window->curveEditor();
  const picking::Polyline two = editor.controlPoints();
  const Vec3 q1 = two[0] + 0.33 * (two[1] - two[0]) + 6.0 * acrossTube();
  const Vec3 q2 = two[0] + 0.66 * (two[1] - two[0]) - 4.0 * acrossTube();
  editor.setControlPoints({two[0], q1, q2, two[1]});
  ui::MprView& coronal = coronalThroughTube();
  QVTKOpenGLNativeWidget* w = coronal.vtkWidget();
  const auto at = [&](const Vec3& p) { return toWidget(w, coronal.renderer(), p); };
  // A right-drag that starts on a point is the pane's zoom: it removes nothing.
  const double pxBefore = mmPerPixel(coronal);
  sendButton(w, QEvent::MouseButtonPress, at(q1), Qt::RightButton, Qt::NoModifier);
  for (int i = 1; i <= 5; ++i) sendButton(w, QEvent::MouseMove, at(q1) + QPointF(0, 6 * i), Qt::RightButton, Qt::NoModifier);
  sendButton(w, QEvent::MouseButtonRelease, at(q1) + QPointF(0, 30), Qt::RightButton, Qt::NoModifier);
  QApplication::processEvents();
  EXPECT_GT(mmPerPixel(coronal), 1.1 * pxBefore) << "the right-drag did not zoom out";
  EXPECT_TRUE(same(editor.controlPoints(), {two[0], q1, q2, two[1]}));

  // A right-click on the middle of the bend removes it; the CPR runs along what is left.
  QSignalSpy changes(&editor, &ui::CurveEditor::curveChanged);
  clickAt(w, at(q1), Qt::RightButton, Qt::NoModifier);
  EXPECT_EQ(changes.count(), 1);
  EXPECT_TRUE(same(editor.controlPoints(), {two[0], q2, two[1]}));
  EXPECT_NEAR(window->cprView()->curveLengthMm(), core::norm(q2 - two[0]) + core::norm(two[1] - q2), 1e-9);
  clickAt(w, at(q2), Qt::RightButton, Qt::NoModifier);
  EXPECT_TRUE(same(editor.controlPoints(), two));
  EXPECT_NEAR(window->cprView()->curveLengthMm(), core::norm(two[1] - two[0]), 1e-9);
  saveArtifact("curve_point_removed");
  // Two points are the least a curve has: the removal is refused and the status says why.
  clickAt(w, at(two[1]), Qt::RightButton, Qt::NoModifier);
  EXPECT_TRUE(same(editor.controlPoints(), two));
  EXPECT_EQ(changes.count(), 2);
  EXPECT_TRUE(window->cprView()->hasCurve());
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("at least two points"))
      << window->statusBar()->currentMessage().toStdString();
}

TEST_F(TraceGuiTest, ShiftClickAwayFromTheCurveAndItsEndsOnlyMovesTheCrosshair) {
  setStraightTubeCurve(true);
  ui::CurveEditor& editor = *window->curveEditor();
  const picking::Polyline before = editor.controlPoints();
  ui::MprView& coronal = coronalThroughTube();
  QVTKOpenGLNativeWidget* w = coronal.vtkWidget();
  QSignalSpy changes(&editor, &ui::CurveEditor::curveChanged);
  // Over the other vessel, level with the curve's middle; then beside a segment, beyond the
  // grab distance (kGrabPx) but nearer to it than to either end.
  const QPointF middle = toWidget(w, coronal.renderer(), before[1]);
  const QPointF across = toWidget(w, coronal.renderer(), before[1] + acrossTube());
  const QPointF unit = (across - middle) / std::hypot((across - middle).x(), (across - middle).y());
  for (const QPointF& p : {toWidget(w, coronal.renderer(), {-20, 0, 0}), middle + (ui::kGrabPx + 6) * unit,
                           toWidget(w, coronal.renderer(), 0.5 * (before[0] + before[1])) -
                               (ui::kGrabPx + 6) * unit}) {
    sendButton(w, QEvent::MouseMove, p, Qt::NoButton, Qt::ShiftModifier);
    EXPECT_NE(w->cursor().shape(), Qt::CrossCursor) << "the cursor promises a point";
    clickAt(w, p, Qt::LeftButton, Qt::ShiftModifier);
    EXPECT_EQ(changes.count(), 0);
    EXPECT_TRUE(same(editor.controlPoints(), before));
    // ... and the click is still the pane's own: it sets the crosshair.
    EXPECT_LT(core::norm(coronal.crosshair() - coronal.widgetToLps(p.toPoint())), 1e-6);
  }
}

TEST_F(TraceGuiTest, AnEditedCurveIsWhatSaveCurveAndExportPicksWrite) {
  setStraightTubeCurve();
  ui::CurveEditor& editor = *window->curveEditor();
  const picking::Polyline two = editor.controlPoints();
  ui::MprView& coronal = coronalThroughTube();
  QVTKOpenGLNativeWidget* w = coronal.vtkWidget();
  const auto at = [&](const Vec3& p) { return toWidget(w, coronal.renderer(), p); };
  clickAt(w, at(two[0] + 0.37 * (two[1] - two[0])), Qt::LeftButton, Qt::ShiftModifier);  // inserted
  clickAt(w, at(two[1] + 8.0 * core::normalized(two[1] - two[0])), Qt::LeftButton, Qt::ShiftModifier);  // extended
  ASSERT_EQ(editor.controlPoints().size(), 4u);
  clickAt(w, at(two[1]), Qt::RightButton, Qt::NoModifier);  // removed
  const picking::Polyline edited = editor.controlPoints();
  ASSERT_EQ(edited.size(), 3u);
  QTemporaryDir dir;
  QString error;
  ASSERT_TRUE(window->saveCurve(dir.path() + "/curve.mrk.json", &error)) << error.toStdString();
  ASSERT_TRUE(window->exportPicks(dir.path() + "/picks.mrk.json", &error)) << error.toStdString();
  // Both files as the markups readers (Slicer's format, independently of the editor) see them.
  EXPECT_TRUE(same(markups::readCurveMarkup((dir.path() + "/curve.mrk.json").toStdString()).pointsLps, edited));
  const markups::Document exported = markups::readMarkupsFile((dir.path() + "/picks.mrk.json").toStdString());
  ASSERT_EQ(exported.curves.size(), 1u);
  EXPECT_TRUE(same(exported.curves[0].pointsLps, edited));
  editor.clear();
  ASSERT_TRUE(window->openCurve(dir.path() + "/curve.mrk.json"));
  EXPECT_TRUE(same(editor.controlPoints(), edited));
}

}  // namespace
