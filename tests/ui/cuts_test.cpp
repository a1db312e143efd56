// Cuts and surfaces in the real window (issue 23; ui/cuts): synthetic mouse events on the 3D
// view drive the scissors and the crop box's handle, on an MPR pane the crop box's edge,
// Clip in Front of the Slice follows a click, and opened meshes and segments' surfaces are
// picked through. Truths: the analytic sphere (the ray's chord through it, where the cut
// leaves it), an exact ray-triangle intersection written here (not picking's), the pane's
// pixel -> LPS mapping from its camera alone (tests/ui/mpr_test_support), and the
// document's history (each cut one step, undone and redone exactly).
#include <QAction>
#include <QApplication>
#include <QFile>
#include <QMessageBox>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>
#include <QUndoStack>
#include <QWheelEvent>
#include <QVTKOpenGLNativeWidget.h>
#include <cmath>

#include <vtkBoxRepresentation.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "render/view_slice.h"
#include "segment/mesh.h"
#include "tests/ui/mpr_test_support.h"
#include "ui/cuts/crop_box_panes.h"
#include "ui/segment/segment_json.h"
#include "ui/segment/segment_tool.h"
#include "ui/views/mpr_view.h"
#include <QSpinBox>
#include <QTableWidget>
#include <vtkCamera.h>
#include "tests/ui/workstation_fixture.h"
#include "ui/cuts/cut_tools.h"
#include "ui/rendering/rendering_panel.h"
#include <QStatusBar>
#include "ui/cuts/cuts_json.h"
#include "ui/document/study_document.h"
#include "ui/rendering/tf_editor.h"
#include "ui/rendering/tf_file.h"
#include <QCheckBox>
#include <QComboBox>
#include <QColorDialog>

namespace wstest {
namespace {

using core::Vec3;

void send(QWidget* w, QEvent::Type type, const QPointF& p, Qt::MouseButtons buttons) {
  QMouseEvent e(type, p, w->mapToGlobal(p.toPoint()), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton,
                buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
  QApplication::processEvents();
}

// A left-button drag through the points (press at the first, release at the last).
void drag(QWidget* w, const std::vector<QPointF>& points) {
  send(w, QEvent::MouseButtonPress, points.front(), Qt::LeftButton);
  for (size_t i = 1; i < points.size(); ++i) send(w, QEvent::MouseMove, points[i], Qt::LeftButton);
  send(w, QEvent::MouseButtonRelease, points.back(), Qt::NoButton);
}

// A UV sphere as an ascii STL (LPS mm, no SPACE header), and its triangles for the truth.
struct Mesh {
  std::vector<std::array<Vec3, 3>> triangles;
};
Mesh uvSphere(const Vec3& c, double r, int rings = 24, int segments = 48) {
  Mesh m;
  const auto at = [&](int i, int j) {
    const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
    return c + r * Vec3{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const Vec3 a = at(i, j), b = at(i + 1, j), d = at(i, j + 1), e = at(i + 1, j + 1);
      if (i > 0) m.triangles.push_back({a, b, d});
      if (i < rings - 1) m.triangles.push_back({d, b, e});
    }
  return m;
}
bool writeStl(const Mesh& m, const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Text)) return false;
  QTextStream out(&f);
  out.setRealNumberPrecision(17);
  out << "solid shell\n";
  for (const auto& t : m.triangles) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (const Vec3& v : t) out << "   vertex " << v.x << ' ' << v.y << ' ' << v.z << '\n';
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid shell\n";
  return true;
}
// The nearest crossing of the ray with the mesh: plain Moller-Trumbore in double.
std::optional<Vec3> firstCrossing(const Mesh& m, const picking::Ray& ray) {
  const Vec3 d = core::normalized(ray.direction);
  double best = 1e300;
  for (const auto& t : m.triangles) {
    const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0], p = core::cross(d, e2);
    const double det = dot(e1, p);
    if (std::abs(det) < 1e-14) continue;
    const Vec3 s = ray.originLps - t[0];
    const double u = dot(s, p) / det;
    const Vec3 q = core::cross(s, e1);
    const double v = dot(d, q) / det, dist = dot(e2, q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && dist > 0) best = std::min(best, dist);
  }
  if (best == 1e300) return std::nullopt;
  return ray.originLps + best * d;
}

// The segment's surface as the test's triangles (the mesh the segment module makes of its voxels).
Mesh trianglesOf(const segment::Mesh& m) {
  Mesh out;
  for (const auto& t : m.triangles)
    out.triangles.push_back({m.verticesLps[size_t(t[0])], m.verticesLps[size_t(t[1])], m.verticesLps[size_t(t[2])]});
  return out;
}

// Bone-like: the sphere's 500 HU opaque within a millimetre, so the pick is its front.
picking::TransferFunction boneTf() {
  picking::TransferFunction tf = faintTf();
  tf.name = "test-bone";
  tf.scalarOpacity.points = {{-1000, 0.0}, {0, 0.0}, {300, 1.0}, {3000, 1.0}};
  return tf;
}

// Whether the ray meets the sphere, and the middle of its chord (the faint TF's WYSIWYP centre).
bool crossesSphere(const picking::Ray& ray) {
  return core::norm(nearestToCentre(ray) - kSphere.centreLps) < kSphere.radiusMm - 2;
}

class CutsTest : public WorkstationTest {
 protected:
  // The scissors' per-sample test is the GPU ray caster's (the CPU one leaves them out of the
  // scene, tested below): pinned, so that Auto on software OpenGL keeps them.
  void SetUp() override {
    ui::setRendererChoice(render::RendererChoice::Gpu);
    WorkstationTest::SetUp();
  }
  void TearDown() override {
    WorkstationTest::TearDown();
    ui::setRendererChoice(render::RendererChoice::Auto);
  }
  ui::CutTools& cuts() { return *window->cutTools(); }
  QUndoStack& history() { return *window->document()->undoStack(); }
  QWidget* view() { return window->dvrView()->vtkWidget(); }
  // Undoes the steps after the last one named `text` (picks are steps too), then that one.
  void undoThrough(const QString& text) {
    while (history().canUndo() && history().undoText() != text) history().undo();
    ASSERT_EQ(history().undoText().toStdString(), text.toStdString());
    history().undo();
  }
  const picking::PickResult& pickAt(const QPoint& p) {
    click(p);
    EXPECT_TRUE(window->lastPick().has_value());
    return window->lastPick()->result;
  }
};

TEST_F(CutsTest, ScissorsDrawnOnTheViewCutTheSphereAlongTheView) {
  openSphereSeries();
  const QPoint c = dvrCentre();
  ASSERT_TRUE(pickAt(c).hit);
  window->setDvrShown(true);
  window->dvrView()->hideSlice();
  const int before = history().count();
  // A closed, non-convex outline (a crescent-free "L") around the centre, drawn with the mouse.
  cuts().scissorsAction()->setChecked(true);
  std::vector<QPointF> outline;
  const std::vector<QPointF> corners{{-25, -25}, {25, -25}, {25, 0}, {0, 0}, {0, 25}, {-25, 25}, {-25, -25}};
  for (size_t k = 0; k + 1 < corners.size(); ++k)
    for (int s = 0; s < 10; ++s) outline.push_back(QPointF(c) + corners[k] + (corners[k + 1] - corners[k]) * (s / 10.0));
  drag(view(), outline);
  EXPECT_FALSE(cuts().scissorsAction()->isChecked()) << "one cut per use of the tool";
  ASSERT_EQ(history().count(), before + 1);
  EXPECT_EQ(history().undoText().toStdString(), "Scissors");
  ASSERT_EQ(window->document()->state().cuts.scissors.size(), 1u);
  saveArtifact("cuts_scissors");

  // Inside the outline the whole ray is cut away: nothing is picked there.
  for (const QPoint d : {QPoint(-12, -12), QPoint(12, -12), QPoint(-12, 12)}) {
    const picking::Ray ray = cameraRay(*window->dvrView(), c + d);
    ASSERT_TRUE(crossesSphere(ray));
    EXPECT_FALSE(pickAt(c + d).hit) << "inside the outline at " << d.x() << ", " << d.y();
  }
  // In the outline's notch (outside it, the L's missing quarter) and beyond it the sphere stays.
  for (const QPoint d : {QPoint(12, 12), QPoint(40, 0)}) {
    const picking::Ray ray = cameraRay(*window->dvrView(), c + d);
    ASSERT_TRUE(crossesSphere(ray));
    const picking::PickResult& r = pickAt(c + d);
    ASSERT_TRUE(r.hit) << "outside the outline at " << d.x() << ", " << d.y();
    EXPECT_LT(core::norm(r.positionLps - nearestToCentre(ray)), 1.5);
  }
  undoThrough("Scissors");
  EXPECT_TRUE(window->document()->state().cuts.scissors.empty());
  history().redo();
  ASSERT_EQ(window->document()->state().cuts.scissors.size(), 1u);
  EXPECT_FALSE(pickAt(c + QPoint(-12, -12)).hit) << "redo cuts it again";
  undoThrough("Scissors");
  EXPECT_TRUE(pickAt(c + QPoint(-12, -12)).hit) << "undo gives the volume back";
}

// On the CPU ray caster scissors cannot be drawn: they stay in the study but leave the scene
// (renderer and picker alike), so what is picked is still what is seen.
TEST_F(CutsTest, TheCpuRayCasterLeavesScissorsOutOfTheSceneAndSaysSo) {
  ui::setRendererChoice(render::RendererChoice::Cpu);
  openSphereSeries();
  ASSERT_EQ(window->series()->scene.renderer, picking::Renderer::Cpu);
  ASSERT_TRUE(crossesSphere(cameraRay(*window->dvrView(), dvrCentre())));
  const picking::PickResult before = pickAt(dvrCentre());
  ASSERT_TRUE(before.hit);
  // A square drawn around the view's centre, cutting away inside.
  window->dvrView()->hideSlice();
  cuts().scissorsAction()->setChecked(true);
  const QPoint c = dvrCentre();
  std::vector<QPointF> outline;
  const std::vector<QPointF> corners{{-40, -40}, {40, -40}, {40, 40}, {-40, 40}, {-40, -40}};
  for (size_t k = 0; k + 1 < corners.size(); ++k)
    for (int s = 0; s < 10; ++s) outline.push_back(QPointF(c) + corners[k] + (corners[k + 1] - corners[k]) * (s / 10.0));
  drag(view(), outline);
  ASSERT_EQ(window->document()->state().cuts.scissors.size(), 1u) << "the cut is kept in the study";
  EXPECT_TRUE(window->series()->scene.scissors.empty()) << "but not in the CPU ray caster's scene";
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("GPU")) << window->statusBar()->currentMessage().toStdString();
  window->clickDvr(QPointF(c + QPoint(30, 0)));  // a new spot: not the same-spot toggle
  window->clickDvr(QPointF(c));
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit) << "nothing cut: the pick still hits";
}

// What the CPU ray caster can cut exactly: the outside of a convex outline, as clip planes
// through the eye and each edge (picking/scissors_planes) that the renderer and the picker
// both clip by. The sphere stays inside the drawn square and is gone outside it.
TEST_F(CutsTest, TheCpuRayCasterCutsOutsideAConvexOutlineByPlanes) {
  ui::setRendererChoice(render::RendererChoice::Cpu);
  openSphereSeries();
  ASSERT_EQ(window->series()->scene.renderer, picking::Renderer::Cpu);
  window->dvrView()->hideSlice();
  auto* mode = window->findChild<QComboBox*>("scissorsMode");
  ASSERT_NE(mode, nullptr);
  mode->setCurrentIndex(1);  // cut outside
  cuts().scissorsAction()->setChecked(true);
  const QPoint c = dvrCentre();
  std::vector<QPointF> outline;
  const std::vector<QPointF> corners{{-20, -20}, {20, -20}, {20, 20}, {-20, 20}, {-20, -20}};
  for (size_t k = 0; k + 1 < corners.size(); ++k)
    for (int s = 0; s < 10; ++s) outline.push_back(QPointF(c) + corners[k] + (corners[k + 1] - corners[k]) * (s / 10.0));
  drag(view(), outline);
  ASSERT_EQ(window->document()->state().cuts.scissors.size(), 1u);
  EXPECT_TRUE(window->series()->scene.scissors.empty()) << "no per-sample test on the CPU ray caster";
  EXPECT_EQ(window->series()->scene.clipPlanes.size(), 4u) << "one plane per side of the square";
  saveArtifact("cuts_scissors_cpu_planes");
  // Inside the square: the uncut chord's middle; outside it (still through the sphere): nothing.
  const QPoint in = c + QPoint(8, -6);
  const picking::PickResult& r = pickAt(in);
  ASSERT_TRUE(r.hit);
  EXPECT_LT(core::norm(r.positionLps - nearestToCentre(cameraRay(*window->dvrView(), in))), 1.5);
  for (const QPoint d : {QPoint(40, 0), QPoint(0, -45), QPoint(-30, 30)}) {
    ASSERT_TRUE(crossesSphere(cameraRay(*window->dvrView(), c + d)));
    EXPECT_FALSE(pickAt(c + d).hit) << "outside the outline at " << d.x() << ", " << d.y();
  }
  // Drawn as picked: just inside each side the sphere is drawn (brighter than the cut-away
  // background just outside it) and picked.
  window->dvrView()->hideSlice();
  window->renderAll();
  const QImage frame = window->dvrView()->vtkWidget()->grabFramebuffer();
  const double dpr = view()->devicePixelRatioF();
  const auto grey = [&](const QPoint& p) { return qGray(frame.pixel(int(p.x() * dpr), int(p.y() * dpr))); };
  for (const QPoint side : {QPoint(1, 0), QPoint(-1, 0), QPoint(0, 1), QPoint(0, -1)}) {
    const QPoint inside = c + 16 * side, outside = c + 24 * side;
    EXPECT_GT(grey(inside), grey(outside) + 20) << "drawn inside the side " << side.x() << ", " << side.y();
    EXPECT_TRUE(pickAt(inside).hit) << "picked inside the side " << side.x() << ", " << side.y();
    window->dvrView()->hideSlice();
  }
}

TEST_F(CutsTest, CropBoxHandleDragIsOneStepAndCropsWhatIsPicked) {
  openSphereSeries();
  const QPoint c = dvrCentre();
  const int before = history().count();
  cuts().cropBoxAction()->trigger();
  ASSERT_EQ(history().count(), before + 1);
  ASSERT_TRUE(window->document()->state().cuts.cropIndex.has_value());
  window->renderAll();
  // The superior face's handle (the box's points 8..13 are the face centres -x +x -y +y -z +z).
  vtkBoxRepresentation* rep = cuts().cropRepresentation();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  rep->GetPolyData(pd);
  double top[3];
  pd->GetPoint(13, top);
  vtkRenderer* ren = window->dvrView()->renderer();
  ren->SetWorldPoint(top[0], top[1], top[2], 1);
  ren->WorldToDisplay();
  double disp[3];
  ren->GetDisplayPoint(disp);
  const double dpr = view()->devicePixelRatioF();
  const QPointF handle(disp[0] / dpr, view()->height() - disp[1] / dpr);
  // Drag it down to 20 px below the view's centre, in steps (one gesture).
  std::vector<QPointF> path;
  const QPointF to(handle.x(), c.y() + 20);
  for (int s = 0; s <= 12; ++s) path.push_back(handle + (to - handle) * (s / 12.0));
  drag(view(), path);
  ASSERT_EQ(history().count(), before + 2) << "the drag is one step";
  EXPECT_EQ(history().undoText().toStdString(), "Crop Box");
  const std::array<double, 6> box = *window->document()->state().cuts.cropIndex;
  const core::Grid& g = window->series()->data.volume->grid;
  const double topZ = g.indexToLps(0, 0, box[5]).z;
  EXPECT_LT(topZ, kSphere.centreLps.z) << "the box's top did not follow the handle below the centre";
  saveArtifact("cuts_crop_box");
  // A ray above the box's top misses; one below it picks the middle of the (uncut) chord.
  const picking::Ray centreRay = cameraRay(*window->dvrView(), c);
  ASSERT_GT(centreRay.originLps.z, topZ);
  EXPECT_FALSE(pickAt(c).hit);
  const QPoint below = c + QPoint(0, 35);
  const picking::Ray lowRay = cameraRay(*window->dvrView(), below);
  ASSERT_LT(nearestToCentre(lowRay).z, topZ - 2);
  ASSERT_TRUE(crossesSphere(lowRay));
  const picking::PickResult& r = pickAt(below);
  ASSERT_TRUE(r.hit);
  EXPECT_LT(core::norm(r.positionLps - nearestToCentre(lowRay)), 1.5);
  undoThrough("Crop Box");
  EXPECT_EQ(window->document()->state().cuts.cropIndex->at(5), g.dims[2] - 1.0) << "undo: the whole volume";
}

TEST_F(CutsTest, ClipInFrontOfTheSliceShowsTheSliceAndMarksThePick) {
  openSphereSeries();
  const QPoint c = dvrCentre();
  EXPECT_FALSE(cuts().clipInFrontOfSlice()) << "no slice yet";
  const picking::PickResult first = pickAt(c);
  ASSERT_TRUE(first.hit);
  window->setDvrShown(true);  // the click shows the slice; keep the volume on
  cuts().clipFrontAction()->trigger();
  const ui::CutsState& s = window->document()->state().cuts;
  ASSERT_TRUE(s.clipPlane && s.markerLps);
  EXPECT_LT(core::norm(*s.markerLps - first.positionLps), 1e-9);
  EXPECT_GT(dot(s.clipPlane->normal, window->dvrView()->viewDirection()), 0.999) << "keeps what lies behind";
  saveArtifact("cuts_clip_front");
  // The sphere in front of the slice is gone: the front of what is seen is the slice plane.
  window->dvrView()->hideSlice();
  click(c + QPoint(10, 0));
  ASSERT_TRUE(window->lastPick() && window->lastPick()->wysiwyp.hit);
  const picking::PickResult& w = window->lastPick()->wysiwyp;
  EXPECT_NEAR(dot(w.frontLps - first.positionLps, s.clipPlane->normal), 0.0, 1.5);
  undoThrough("Clip in Front of the Slice");
  EXPECT_FALSE(window->document()->state().cuts.clipPlane.has_value());
}

// The clip plane follows its slice: three wheel notches in the 3D view move the plane and the
// marker with the slice (the plane's point bit-equal to the slice's, its normal kept, the
// marker by the same distance along it), as one step once the slice rests; what is picked
// then starts at the moved plane; undo puts the plane back bit-equal.
TEST_F(CutsTest, TheClipPlaneFollowsItsSliceAsOneStep) {
  openSphereSeries();
  const QPoint c = dvrCentre();
  ASSERT_TRUE(pickAt(c).hit);
  window->setDvrShown(true);
  ASSERT_TRUE(cuts().clipInFrontOfSlice());
  const ui::CutsState before = window->document()->state().cuts;
  const int steps = history().count();
  QWidget* w = window->dvrView()->vtkWidget();
  for (int k = 0; k < 3; ++k) {
    QWheelEvent e(QPointF(c), QPointF(w->mapToGlobal(c)), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                  Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
  }
  EXPECT_EQ(history().count(), steps) << "no step while the slice moves";
  QTest::qWait(ui::CutTools::kFollowRestMs + 300);
  const ui::CutsState after = window->document()->state().cuts;
  ASSERT_TRUE(after.clipPlane && after.markerLps);
  const Vec3 slicePoint = window->dvrView()->slice().pointLps();
  EXPECT_EQ(core::norm(after.clipPlane->pointLps - slicePoint), 0.0);
  EXPECT_EQ(core::norm(after.clipPlane->normal - before.clipPlane->normal), 0.0);
  const Vec3 n = core::normalized(before.clipPlane->normal);
  const double moved = dot(slicePoint - before.clipPlane->pointLps, n);
  EXPECT_GT(std::abs(moved), 1.0) << "three slices";
  const Vec3 markerShift = *after.markerLps - *before.markerLps;
  EXPECT_NEAR(core::norm(markerShift - moved * n), 0.0, 1e-9);
  EXPECT_EQ(history().count(), steps + 1);
  EXPECT_EQ(history().undoText().toStdString(), "Move the Clip Plane with the Slice");
  window->dvrView()->hideSlice();
  click(c + QPoint(10, 0));
  ASSERT_TRUE(window->lastPick() && window->lastPick()->wysiwyp.hit);
  EXPECT_NEAR(dot(window->lastPick()->wysiwyp.frontLps - slicePoint, n), 0.0, 1.5);
  undoThrough("Move the Clip Plane with the Slice");  // the click's pick is a step after it
  const ui::CutsState& undone = window->document()->state().cuts;
  ASSERT_TRUE(undone.clipPlane);
  EXPECT_EQ(core::norm(undone.clipPlane->pointLps - before.clipPlane->pointLps), 0.0);
}

TEST_F(CutsTest, SurfacesArePickedThroughWhenFaintAndPickedWhenStrong) {
  openSphereSeries();
  QTemporaryDir dir;
  const Mesh shell = uvSphere(kSphere.centreLps, kSphere.radiusMm + 8);
  ASSERT_TRUE(writeStl(shell, dir.filePath("shell.stl")));
  QFile bad(dir.filePath("bad.stl"));
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write("this is not a mesh");
  bad.close();
  EXPECT_FALSE(cuts().openSurface(dir.filePath("bad.stl")));
  EXPECT_TRUE(wstest::waitFor([] { return QApplication::activeModalWidget() || !qApp->topLevelWidgets().isEmpty(); }, 1000));
  auto* dialog = window->findChild<QMessageBox*>("surfaceErrorDialog");
  ASSERT_NE(dialog, nullptr) << "a bad file opens a dialog";
  dialog->close();

  ASSERT_TRUE(cuts().openSurface(dir.filePath("shell.stl")));
  cuts().setSurfaceLook(0, 0.1, {0.3, 0.8, 1.0}, true);
  const QPoint at = dvrCentre() + QPoint(8, -5);
  const picking::Ray ray = cameraRay(*window->dvrView(), at);
  const std::optional<Vec3> truth = firstCrossing(shell, ray);
  ASSERT_TRUE(truth.has_value());
  // Faint: the sphere behind it dominates.
  picking::PickResult r = pickAt(at);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.kind, picking::PickResult::Kind::Volume);
  EXPECT_GE(r.surfaceCrossings, 2);
  EXPECT_LT(core::norm(r.positionLps - nearestToCentre(ray)), 1.5);
  saveArtifact("cuts_surface_faint");
  // Strong: the shell is what is seen and picked, on the exact crossing.
  cuts().setSurfaceLook(0, 0.9, {0.3, 0.8, 1.0}, true);
  window->setDvrShown(true);
  r = pickAt(at);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.kind, picking::PickResult::Kind::Surface);
  EXPECT_LT(core::norm(r.positionLps - *truth), 0.05);
  saveArtifact("cuts_surface_strong");
  // Hidden: not in the pick at all; removed: gone from the document; undo brings it back.
  cuts().setSurfaceLook(0, 0.9, {0.3, 0.8, 1.0}, false);
  window->setDvrShown(true);
  EXPECT_EQ(pickAt(at).surfaceCrossings, 0);
  cuts().removeSurface(0);
  EXPECT_TRUE(window->document()->state().cuts.surfaces.empty());
  undoThrough("Remove Surface");
  ASSERT_EQ(window->document()->state().cuts.surfaces.size(), 1u);
}

// VTK's CPU ray caster cannot composite translucent geometry inside its volume (with depth
// peeling it drew garbage that changed every frame): there surfaces are opaque for renderer
// and picker alike, the study keeps their opacity, and the status bar says why.
TEST_F(CutsTest, TheCpuRayCasterDrawsSurfacesOpaqueAndSaysSo) {
  ui::setRendererChoice(render::RendererChoice::Cpu);
  openSphereSeries();
  ASSERT_EQ(window->series()->scene.renderer, picking::Renderer::Cpu);
  QTemporaryDir dir;
  const Mesh shell = uvSphere(kSphere.centreLps, kSphere.radiusMm + 8);
  ASSERT_TRUE(writeStl(shell, dir.filePath("shell.stl")));
  ASSERT_TRUE(cuts().openSurface(dir.filePath("shell.stl")));
  cuts().setSurfaceLook(0, 0.1, {0.3, 0.8, 1.0}, true);
  EXPECT_EQ(window->document()->state().cuts.surfaces[0].opacity, 0.1) << "the study keeps the opacity";
  ASSERT_EQ(window->series()->scene.surfaces.size(), 1u);
  EXPECT_EQ(window->series()->scene.surfaces[0].opacity, 1.0);
  EXPECT_TRUE(window->statusBar()->currentMessage().contains("GPU")) << window->statusBar()->currentMessage().toStdString();
  const QPoint at = dvrCentre() + QPoint(8, -5);
  const std::optional<Vec3> truth = firstCrossing(shell, cameraRay(*window->dvrView(), at));
  ASSERT_TRUE(truth.has_value());
  // Picked where it is drawn: the shell's front (faint at 0.1, the sphere behind would win).
  const picking::PickResult r = pickAt(at);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.kind, picking::PickResult::Kind::Surface);
  EXPECT_LT(core::norm(r.positionLps - *truth), 0.05);
  window->dvrView()->hideSlice();
  window->setDvrShown(true);
  const auto frame = [this] {
    window->renderAll();
    return window->dvrView()->vtkWidget()->grabFramebuffer();
  };
  const QImage first = frame(), second = frame();
  EXPECT_TRUE(first == second) << "two frames of the same scene differ";
  saveArtifact("cuts_cpu_surface_opaque");
  const double dpr = window->dvrView()->vtkWidget()->devicePixelRatioF();
  const QColor seen = first.pixelColor(int(at.x() * dpr), int(at.y() * dpr));
  EXPECT_GT(seen.blue() - seen.red(), 60) << "the shell's colour is what is seen there";
  ui::setRendererChoice(render::RendererChoice::Gpu);  // the fixture's
}

TEST_F(CutsTest, TransferFunctionColoursAndGradientOpacityAreUndoableEdits) {
  openSphereSeries();
  auto* editor = window->findChild<ui::TfEditor*>();
  auto* gradient = window->findChild<QCheckBox*>("gradientOpacityBox");
  ASSERT_TRUE(editor && gradient);
  const picking::TransferFunction before = window->series()->scene.tf;
  const int steps = history().count();
  // Double-click the colour strip between two stops: a new stop, one step.
  const QRectF strip = editor->colourStripRect();
  const QPoint at(int(strip.left() + 0.37 * strip.width()), int(strip.center().y()));
  ASSERT_LT(editor->colourStopNear(at), 0);
  QTest::mouseDClick(editor, Qt::LeftButton, Qt::NoModifier, at);
  ASSERT_EQ(window->series()->scene.tf.color.size(), before.color.size() + 1);
  EXPECT_EQ(history().count(), steps + 1);
  EXPECT_EQ(history().undoText().toStdString(), "Edit Colour");
  // Click it: the colour dialog; choosing red makes that stop red in the scene.
  const int stop = editor->colourStopNear(at);
  ASSERT_GE(stop, 0);
  QTest::mouseClick(editor, Qt::LeftButton, Qt::NoModifier, at);
  auto* dialog = editor->findChild<QColorDialog*>("tfColourDialog");
  ASSERT_NE(dialog, nullptr);
  dialog->setCurrentColor(QColor(255, 0, 0));
  dialog->accept();
  QApplication::processEvents();
  const auto& c = window->series()->scene.tf.color[size_t(stop)];
  EXPECT_EQ(c[1], 1.0);
  EXPECT_EQ(c[2], 0.0);
  EXPECT_EQ(history().count(), steps + 2);
  saveArtifact("tf_colour_stop");
  // Gradient opacity on: the scene's switch (with a ramp, the TF had none), one step.
  gradient->click();
  EXPECT_TRUE(window->series()->scene.gradientOpacity);
  EXPECT_FALSE(window->series()->scene.tf.gradientOpacity.points.empty());
  EXPECT_EQ(history().undoText().toStdString(), "Gradient Opacity On");
  history().undo();
  EXPECT_FALSE(window->series()->scene.gradientOpacity);
  EXPECT_FALSE(gradient->isChecked());
  history().undo();
  history().undo();
  EXPECT_TRUE(ui::sameTransferFunction(window->series()->scene.tf, before)) << "undo gives the TF back exactly";
}

// A colour stop dragged along the strip lands on the value under the release point (kept
// between its neighbours) in one step; a colour previewed in its dialog and cancelled leaves
// the transfer function and the history as they were.
TEST_F(CutsTest, ColourStopDragIsOneStepAndACancelledColourChangesNothing) {
  openSphereSeries();
  auto* editor = window->findChild<ui::TfEditor*>();
  ASSERT_NE(editor, nullptr);
  // Three stops at 20, 45 and 70 % of the strip (the editor's axis is the series' range).
  const QRectF strip = editor->colourStripRect();
  const double x0 = editor->xOfValue(0), perValue = (editor->xOfValue(100) - x0) / 100;
  const auto valueAtFraction = [&](double f) { return (strip.left() + f * strip.width() - x0) / perValue; };
  picking::TransferFunction three = window->series()->scene.tf;
  three.color = {{valueAtFraction(0.2), 0.1, 0.1, 0.6}, {valueAtFraction(0.45), 0.9, 0.5, 0.0},
                 {valueAtFraction(0.7), 1.0, 1.0, 1.0}};
  window->setTransferFunction(three);
  const picking::TransferFunction before = window->series()->scene.tf;
  ASSERT_EQ(before.color.size(), 3u);
  const int steps = history().count();
  const int y = int(strip.center().y());
  const QPoint grab(int(std::lround(editor->xOfValue(before.color[1][0]))), y);
  ASSERT_EQ(editor->colourStopNear(grab), 1);
  // Halfway towards the next stop, then beyond it: the stop stops at its neighbour.
  const double halfway = 0.5 * (editor->xOfValue(before.color[1][0]) + editor->xOfValue(before.color[2][0]));
  const auto moveTo = [editor](const QPoint& at) {  // the button held (QTest::mouseMove sends none)
    QMouseEvent move(QEvent::MouseMove, at, editor->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(editor, &move);
  };
  QTest::mousePress(editor, Qt::LeftButton, Qt::NoModifier, grab);
  moveTo(QPoint(int(halfway), y));
  const double movedTo = window->series()->scene.tf.color[1][0];
  EXPECT_GT(movedTo, before.color[1][0]);
  EXPECT_LT(movedTo, before.color[2][0]);
  moveTo(QPoint(int(editor->xOfValue(before.color[2][0])) + 40, y));
  QTest::mouseRelease(editor, Qt::LeftButton, Qt::NoModifier, QPoint(int(editor->xOfValue(before.color[2][0])) + 40, y));
  const auto& c = window->series()->scene.tf.color;
  EXPECT_EQ(c[1][0], before.color[2][0]) << "a stop never passes its neighbour";
  EXPECT_EQ(c[1][1], before.color[1][1]) << "a drag moves the stop, not its colour";
  EXPECT_EQ(history().count(), steps + 1);
  EXPECT_EQ(history().undoText().toStdString(), "Edit Colour");
  EXPECT_EQ(editor->findChild<QColorDialog*>("tfColourDialog"), nullptr) << "a drag opened the colour dialog";
  history().undo();
  EXPECT_TRUE(ui::sameTransferFunction(window->series()->scene.tf, before));
  // The dialog: a colour previewed in the scene, then Cancel.
  QTest::mouseClick(editor, Qt::LeftButton, Qt::NoModifier, grab);
  auto* dialog = editor->findChild<QColorDialog*>("tfColourDialog");
  ASSERT_NE(dialog, nullptr);
  dialog->setCurrentColor(QColor(255, 0, 255));
  EXPECT_EQ(window->series()->scene.tf.color[1][2], 0.0) << "the chosen colour is not previewed";
  dialog->reject();
  QApplication::processEvents();
  EXPECT_TRUE(ui::sameTransferFunction(window->series()->scene.tf, before)) << "Cancel must put the colour back exactly";
  EXPECT_EQ(history().index(), steps) << "a cancelled colour made a step";
  EXPECT_TRUE(history().canRedo()) << "a step was pushed over the undone drag";
}

TEST_F(CutsTest, CutsReadBackBitEqualFromTheirJson) {
  ui::CutsState s;
  s.frameOfReferenceUid = "1.2.3";
  s.cropIndex = std::array<double, 6>{0.1, 40.3333333333333, 2, 50.7, 1.0 / 3, 47};
  s.clipPlane = picking::ClipPlane{{1.0 / 7, -2.5, 3e-9}, core::normalized({0.3, -0.7, 0.1})};
  s.markerLps = Vec3{1.0 / 3, 2.0 / 3, -1.0 / 9};
  picking::ScissorsCut cut;
  cut.originLps = {0.1, 0.2, 0.3};
  cut.eyeLps = Vec3{10.0 / 3, -400.1, 7};
  cut.polygonMm = {{0, 0}, {1.0 / 3, 0}, {0, 2.0 / 7}};
  cut.cutInside = false;
  s.scissors = {cut};
  s.surfaces = {{"/tmp/a.stl", "a.stl", 1.0 / 3, {0.1, 0.2, 0.3}, false}};
  EXPECT_TRUE(ui::cutsFromJson(ui::cutsJson(s)) == s);
}

}  // namespace
}  // namespace wstest

namespace wstest {
namespace {

// A segment (a ball painted with the brush) in front of the bone-like sphere: its surface is
// a surface of the scene, drawn and picked alike. Strong, the click picks the segment's
// surface on the exact crossing of the ray with its triangles; faint, the bone behind it;
// hidden (its tick in the Segments dock), it is not in the ray at all.
TEST_F(CutsTest, SegmentSurfacesArePickedAsTheyAreDrawn) {
  openSphereSeries();
  window->setTransferFunction(boneTf());
  window->dvrView()->hideSlice();
  const QPoint at = dvrCentre() + QPoint(6, -4);
  const picking::Ray ray = cameraRay(*window->dvrView(), at);
  const Vec3 d = core::normalized(ray.direction);
  const Vec3 entry = sphereEntry(ray);
  ui::SegmentTool& tool = *window->segmentTool();
  tool.setBrushRadiusMm(5);
  tool.beginStroke(false);
  tool.strokeTo(entry - 3.0 * d);  // its front 8 mm in front of the bone, its back inside it
  tool.endStroke();
  ASSERT_TRUE(wstest::waitForSegmentsDerived(*window));  // the stroke's surface comes from the worker
  ASSERT_EQ(tool.count(), 1);
  ASSERT_EQ(window->series()->scene.surfaces.size(), 1u) << "the segment is a surface of the scene";
  const Mesh segmentMesh = trianglesOf(segment::labelSurface(tool.labelMap(0), 1, 0.5));
  const std::optional<Vec3> truth = firstCrossing(segmentMesh, ray);
  ASSERT_TRUE(truth.has_value());
  EXPECT_GT(dot(entry - *truth, d), 5.0) << "the segment's surface lies in front of the bone";

  // Strong (opaque, as a new segment is): the surface, on the exact crossing.
  picking::PickResult r = pickAt(at);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.kind, picking::PickResult::Kind::Surface);
  EXPECT_EQ(window->series()->scene.surfaces[size_t(r.surface)].name, tool.segmentAt(0).name);
  EXPECT_LT(core::norm(r.positionLps - *truth), 0.05);
  window->dvrView()->hideSlice();
  window->setDvrShown(true);
  saveArtifact("cuts_segment_strong");
  // Seen as picked: the pixel shows the segment's colour (red), not the white bone.
  const auto pixel = [this](const QPoint& p) {
    window->renderAll();
    const QImage frame = window->dvrView()->vtkWidget()->grabFramebuffer();
    const double dpr = window->dvrView()->vtkWidget()->devicePixelRatioF();
    return frame.pixelColor(int(p.x() * dpr), int(p.y() * dpr));
  };
  QColor seen = pixel(at);
  EXPECT_GT(seen.red() - seen.green(), 60) << "strong: the segment is drawn there";

  // Faint (the dock's opacity box): the bone behind it is what is seen and picked.
  auto* opacity = window->findChild<QSpinBox*>("segmentOpacity");
  ASSERT_NE(opacity, nullptr);
  tool.select(0);
  QApplication::processEvents();
  ASSERT_TRUE(opacity->isEnabled());
  opacity->setValue(10);
  EXPECT_EQ(history().undoText().toStdString(), "Segment Opacity");
  EXPECT_EQ(tool.segmentAt(0).opacity, 0.1);
  ASSERT_EQ(window->series()->scene.surfaces.size(), 1u);
  EXPECT_EQ(window->series()->scene.surfaces[0].opacity, 0.1);
  r = pickAt(at + QPoint(30, 0));  // a new spot: not the same-spot toggle
  r = pickAt(at);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.kind, picking::PickResult::Kind::Volume);
  EXPECT_GE(r.surfaceCrossings, 1);
  EXPECT_LT(core::norm(r.frontLps - entry), 1.0) << "the bone's front, within half a voxel";
  window->dvrView()->hideSlice();
  window->setDvrShown(true);
  saveArtifact("cuts_segment_faint");
  seen = pixel(at);
  EXPECT_GT(seen.green(), 150) << "faint: the white bone is seen through the segment";
  EXPECT_GT(seen.red() - seen.green(), 3) << "faint: the segment tints it";

  // Hidden (the tick): neither drawn nor in the ray.
  auto* table = window->findChild<QTableWidget*>("segmentsTable");
  ASSERT_NE(table, nullptr);
  table->item(0, 0)->setCheckState(Qt::Unchecked);
  EXPECT_EQ(history().undoText().toStdString(), "Hide Segment");
  EXPECT_FALSE(tool.segmentAt(0).visible);
  EXPECT_TRUE(window->series()->scene.surfaces.empty());
  pickAt(at + QPoint(30, 0));
  r = pickAt(at);
  EXPECT_EQ(r.surfaceCrossings, 0);
  EXPECT_EQ(r.kind, picking::PickResult::Kind::Volume);
  window->dvrView()->hideSlice();
  window->setDvrShown(true);
  seen = pixel(at);
  EXPECT_LE(std::abs(seen.red() - seen.green()), 3) << "hidden: the bone, untinted";
  // Undo shows it again, at its faint opacity.
  undoThrough("Hide Segment");
  ASSERT_EQ(window->series()->scene.surfaces.size(), 1u);
  EXPECT_EQ(window->series()->scene.surfaces[0].opacity, 0.1);
  // Sessions keep the look: read back equal, hidden or shown.
  std::vector<ui::Segment> segments = window->document()->state().segments;
  EXPECT_EQ(ui::segmentsFromJson(ui::segmentsJson(segments)), segments);
  segments[0].visible = false;
  EXPECT_EQ(ui::segmentsFromJson(ui::segmentsJson(segments)), segments);
}

// The crop box in an MPR pane: its superior edge dragged with the mouse in the coronal pane
// moves the box's superior face to the point under the release (the pane's camera says
// where that is), as one step; undo gives the box before bit-equal; the 3D pick above the new
// face no longer reaches the cropped part of the sphere.
TEST_F(CutsTest, CropBoxEdgeDraggedInAPaneMovesItsFace) {
  openSphereSeries();
  cuts().cropBoxAction()->trigger();
  window->renderAll();
  QApplication::processEvents();
  const std::array<double, 6> whole = *window->document()->state().cuts.cropIndex;
  ui::MprView& pane = *window->mprView(render::PatientPlane::Coronal);
  ui::CropBoxPanes& panes = *window->cropBoxPanes();
  const render::CropBoxCut& cut = panes.cutIn(1);
  ASSERT_EQ(cut.cornersLps.size(), 4u) << "the coronal plane cuts the whole-volume box in a rectangle";
  // The superior edge (face 5: k high) and its middle on screen, from the pane's camera alone.
  size_t top = 99;
  for (size_t i = 0; i < cut.edgeFace.size(); ++i)
    if (cut.edgeFace[i] == 5) top = i;
  ASSERT_LT(top, 4u);
  vtkCamera* camera = pane.renderer()->GetActiveCamera();
  const int w = pane.vtkWidget()->width(), h = pane.vtkWidget()->height();
  const Vec3 mid = 0.5 * (cut.cornersLps[top] + cut.cornersLps[(top + 1) % 4]);
  const QPointF edge = mprtest::lpsToPixel(camera, w, h, mid);
  ASSERT_GT(edge.y(), 2) << "the box's top edge is in view";
  const QPoint from(int(std::lround(edge.x() + 30)), int(std::lround(edge.y())));
  const QPoint to(from.x(), h / 2 - 25);
  EXPECT_EQ(panes.facesAt(1, from), std::vector<int>{5});
  const int before = history().count();
  mprtest::sendLeftDrag(pane, from, to);
  ASSERT_EQ(history().count(), before + 1) << "the drag is one step";
  EXPECT_EQ(history().undoText().toStdString(), "Crop Box");
  const std::array<double, 6> box = *window->document()->state().cuts.cropIndex;
  const core::Grid& g = window->series()->data.volume->grid;
  const Vec3 release = mprtest::pixelToLps(camera, w, h, to, pane.crosshair());
  EXPECT_NEAR(box[5], g.lpsToIndex(release).z, 1e-6) << "the superior face is under the release point";
  for (int f = 0; f < 5; ++f) EXPECT_EQ(box[size_t(f)], whole[size_t(f)]) << "face " << f << " stays";
  EXPECT_LT(box[5], whole[5]);
  // The pane draws the new box: its superior edge on the new face.
  ASSERT_EQ(panes.cutIn(1).cornersLps.size(), 4u);
  for (const Vec3& c : panes.cutIn(1).cornersLps) EXPECT_LE(g.lpsToIndex(c).z, box[5] + 1e-9);
  const QImage shot = mprtest::grabPane(pane);
  mprtest::saveScreenshot(shot, "cuts_crop_box_coronal");
  saveArtifact("cuts_crop_box_pane");

  // The 3D view: a ray through the sphere entirely above the new face picks nothing now.
  const double topZ = g.indexToLps(0, 0, box[5]).z;
  QPoint above = dvrCentre();
  for (int dy = 0; dy < 300; ++dy) {
    above = dvrCentre() - QPoint(0, dy);
    if (nearestToCentre(cameraRay(*window->dvrView(), above)).z > topZ + 6) break;
  }
  const picking::Ray ray = cameraRay(*window->dvrView(), above);
  ASSERT_TRUE(crossesSphere(ray));
  ASSERT_GT(nearestToCentre(ray).z, topZ + 6);
  EXPECT_FALSE(pickAt(above).hit) << "the sphere above the cropped face is cut away";
  // Undo: the box before the drag, bit-equal, and the pick reaches the sphere there again.
  undoThrough("Crop Box");
  EXPECT_EQ(*window->document()->state().cuts.cropIndex, whole);
  history().redo();
  EXPECT_EQ(*window->document()->state().cuts.cropIndex, box);
  history().undo();
  window->clickDvr(QPointF(above + QPoint(2, 0)));
  EXPECT_TRUE(pickAt(above).hit);
}

}  // namespace
}  // namespace wstest
