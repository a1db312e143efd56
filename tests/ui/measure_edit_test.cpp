// Editing rulers and angles after they are placed (ui/measure/measure_editing) in the real window, on
// the oblique sphere of tests/ui/measure_fixture.h, with synthetic mouse events as the window
// system delivers them. Truths: the pane's own widgetToLps of the release pixel and its slice
// plane (sliceToLps), distances and angles computed here from the points, the analytic sphere
// surface under a 3D-view click, and exact equality of what was written and read back.
#include <QTableWidget>
#include <QTemporaryDir>
#include <cmath>
#include <iostream>
#include <optional>

#include <vtkActor2DCollection.h>
#include <vtkCoordinate.h>
#include <vtkMatrix4x4.h>
#include <vtkTextActor.h>

#include "tests/ui/measure_fixture.h"
#include "tests/ui/mpr_test_support.h"

namespace {

using core::Vec3;
using measuretest::kCentre;
using measuretest::kHalfVoxel;
using ui::MeasureTool;
using ui::MprView;

class MeasureEditTest : public measuretest::MeasureToolTest {
 protected:
  MprView& axial() { return *window->mprView(render::PatientPlane::Axial); }
  QTableWidget& table() { return *window->findChild<QTableWidget*>("measurementsTable"); }
  // The axial slice through the sphere's centre; a point there at the centre of the pixel
  // nearest to the LPS point given, so the test's points lie exactly on the slice.
  void showCentralAxialSlice() {
    hideVolume();
    axial().setCrosshair(kCentre);
    QApplication::processEvents();
  }
  Vec3 onSlice(const Vec3& lps) { return axial().widgetToLps(mprPixel(axial(), lps)); }
  double offSliceMm(const Vec3& p) {
    vtkMatrix4x4* m = axial().sliceToLps();
    const Vec3 origin{m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3)};
    const Vec3 normal{m->GetElement(0, 2), m->GetElement(1, 2), m->GetElement(2, 2)};
    return dot(p - origin, core::normalized(normal));
  }
  // A left drag in the axial pane: press at from, two moves, release at to.
  void drag(const QPoint& from, const QPoint& to) { mprtest::sendLeftDrag(axial(), from, to); }
  // Where a pane's window draws the label that starts with prefix ("L-1 "), in LPS.
  static std::optional<Vec3> labelPosition(QVTKOpenGLNativeWidget* widget, const QString& prefix) {
    for (vtkTextActor* text : measuretest::textActors(widget)) {
      if (!QString::fromUtf8(text->GetInput()).startsWith(prefix)) continue;
      const double* v = text->GetPositionCoordinate()->GetValue();
      return Vec3{v[0], v[1], v[2]};
    }
    return std::nullopt;
  }
};

double degreesBetween(const Vec3& u, const Vec3& v) {
  return std::acos(dot(u, v) / (norm(u) * norm(v))) * 180.0 / M_PI;
}

TEST_F(MeasureEditTest, DraggingARulerEndInTheAxialPaneMovesItOnTheSlice) {
  showCentralAxialSlice();
  const Vec3 a = onSlice(kCentre + Vec3{-10, -5, 0}), b = onSlice(kCentre + Vec3{12, 6, 0});
  tool().setKind(MeasureTool::Kind::Ruler);
  tool().placePoint(a);
  tool().placePoint(b);
  tool().setKind(MeasureTool::Kind::None);  // editing needs no tool
  const Vec3 crosshair = axial().crosshair();
  const render::WindowLevel wl = axial().windowLevel();
  const QPoint from = axial().lpsToWidget(a).toPoint(), to = from + QPoint(-37, 23);
  mprtest::sendMouse(axial(), QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  mprtest::sendMouse(axial(), QEvent::MouseMove, from + QPoint(-20, 10), Qt::NoButton, Qt::LeftButton);
  QApplication::processEvents();
  // Live: the dock's value follows the point while the button is still down.
  const Vec3 halfway = axial().widgetToLps(from + QPoint(-20, 10));
  EXPECT_EQ(table().item(0, 1)->text(), QString("%1 mm").arg(norm(b - halfway), 0, 'f', 1));
  saveArtifact("ruler_dragging");  // the grabbed end drawn larger, in magenta
  mprtest::sendMouse(axial(), QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
  mprtest::sendMouse(axial(), QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  QApplication::processEvents();

  const markups::Line& line = tool().measurements().lines.at(0);
  EXPECT_LT(norm(line.pointsLps[0] - axial().widgetToLps(to)), 1e-6);
  EXPECT_NEAR(offSliceMm(line.pointsLps[0]), 0, 1e-6);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(line.pointsLps[1][c], b[c]);  // the other end stays
  const double expected = norm(axial().widgetToLps(to) - b);
  EXPECT_NEAR(line.lengthMm(), expected, 1e-6);
  EXPECT_EQ(table().item(0, 1)->text(), QString("%1 mm").arg(expected, 0, 'f', 1));
  std::cout << "dragged end moved " << norm(line.pointsLps[0] - a) << " mm; ruler " << expected << " mm\n";
  EXPECT_GT(norm(line.pointsLps[0] - a), 10.0);  // it really moved
  // The label moved with it, to the new middle; the drag was not the pane's W/L or click.
  const std::optional<Vec3> label = labelPosition(axial().vtkWidget(), "L-1 ");
  ASSERT_TRUE(label);
  EXPECT_LT(norm(*label - 0.5 * (line.pointsLps[0] + b)), 1e-6);
  EXPECT_EQ(norm(axial().crosshair() - crosshair), 0);
  EXPECT_EQ(axial().windowLevel().window, wl.window);
  EXPECT_EQ(axial().windowLevel().level, wl.level);
  saveArtifact("ruler_dragged");
}

TEST_F(MeasureEditTest, DraggingAnAngleVertexWhileTheToolIsOnGivesTheNewAngle) {
  showCentralAxialSlice();
  const Vec3 end1 = onSlice(kCentre + Vec3{15, 0, 0}), vertex = onSlice(kCentre), end2 = onSlice(kCentre + Vec3{0, 15, 0});
  tool().setKind(MeasureTool::Kind::Angle);
  for (const Vec3& p : {end1, vertex, end2}) tool().placePoint(p);
  const QPoint from = axial().lpsToWidget(vertex).toPoint() + QPoint(3, -2);  // a few px off still grabs
  const QPoint to = from + QPoint(-30, -45);
  drag(from, to);
  const markups::Angle& angle = tool().measurements().angles.at(0);
  const Vec3 moved = axial().widgetToLps(to);
  EXPECT_LT(norm(angle.pointsLps[1] - moved), 1e-6);
  EXPECT_NEAR(offSliceMm(angle.pointsLps[1]), 0, 1e-6);
  const double expected = degreesBetween(end1 - moved, end2 - moved);
  EXPECT_NEAR(angle.angleDeg(), expected, 1e-6);
  EXPECT_EQ(table().item(0, 1)->text(), QString("%1\u00b0").arg(expected, 0, 'f', 1));
  std::cout << "angle after the vertex drag " << angle.angleDeg() << " deg (was 90)\n";
  EXPECT_GT(std::abs(expected - 90.0), 10.0);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(angle.pointsLps[0][c], end1[c]);
    EXPECT_EQ(angle.pointsLps[2][c], end2[c]);
  }
  // The press grabbed: no point of a new angle was placed; the tool is still on.
  EXPECT_TRUE(tool().pendingPoints().empty());
  EXPECT_EQ(tool().measurements().angles.size(), 1u);
  EXPECT_EQ(tool().kind(), MeasureTool::Kind::Angle);
  saveArtifact("angle_vertex_dragged");
}

TEST_F(MeasureEditTest, APressAwayFromEveryPointKeepsThePanesMeaning) {
  showCentralAxialSlice();
  const Vec3 a = onSlice(kCentre + Vec3{-10, 0, 0}), b = onSlice(kCentre + Vec3{10, 0, 0});
  tool().setKind(MeasureTool::Kind::Ruler);
  tool().placePoint(a);
  tool().placePoint(b);
  tool().setKind(MeasureTool::Kind::None);
  const QPoint away = axial().lpsToWidget(a).toPoint() + QPoint(0, 40);
  const markups::Document before = tool().measurements();
  drag(away, away + QPoint(2, 1));  // a click (within the 4 px slop), with a move
  const auto unchanged = [&] {
    const markups::Line& line = tool().measurements().lines.at(0);
    for (int p = 0; p < 2; ++p)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(line.pointsLps[size_t(p)][c], before.lines[0].pointsLps[size_t(p)][c]);
  };
  unchanged();
  // The pane's click: the crosshair went to the slice point under the release.
  EXPECT_LT(norm(axial().crosshair() - axial().widgetToLps(away + QPoint(2, 1))), 1e-6);
  // With a tool on, the same click places a point.
  tool().setKind(MeasureTool::Kind::Ruler);
  drag(away, away);
  unchanged();
  ASSERT_EQ(tool().pendingPoints().size(), 1u);
  EXPECT_LT(norm(tool().pendingPoints()[0] - axial().widgetToLps(away)), 1e-6);
}

TEST_F(MeasureEditTest, ShiftClickInTheDvrRepicksTheSelectedMeasurementsNearestEnd) {
  // Inside the sphere, near the screen's centre; the other end far off to the side and up.
  const Vec3 inner = kCentre + Vec3{3, 0, -4}, outer = kCentre + Vec3{22, 0, 20};
  tool().setKind(MeasureTool::Kind::Ruler);
  tool().placePoint(inner);
  tool().placePoint(outer);
  tool().setKind(MeasureTool::Kind::None);
  table().selectRow(0);
  QApplication::processEvents();
  ASSERT_EQ(tool().selected(), 0);
  const QPoint at = dvrCentre() + QPoint(9, -6);
  const Vec3 truth = measuretest::entry(wstest::cameraRay(dvr(), at));
  QTest::mouseClick(dvr().vtkWidget(), Qt::LeftButton, Qt::ShiftModifier, at);
  QApplication::processEvents();
  const markups::Line& line = tool().measurements().lines.at(0);
  std::cout << "re-picked end off the analytic front surface by " << norm(line.pointsLps[0] - truth) << " mm\n";
  EXPECT_LT(norm(line.pointsLps[0] - truth), kHalfVoxel);
  EXPECT_GT(norm(inner - truth), 10.0);  // it really moved: the old end was deep inside
  for (int c = 0; c < 3; ++c) EXPECT_EQ(line.pointsLps[1][c], outer[c]);
  EXPECT_EQ(table().item(0, 1)->text(), QString("%1 mm").arg(norm(outer - line.pointsLps[0]), 0, 'f', 1));
  EXPECT_FALSE(window->lastPick().has_value());  // the Shift+click was the ruler's, not a click-to-slice
  saveArtifact("ruler_repicked");
  // With nothing selected, a Shift+click is a click-to-slice as before.
  table().clearSelection();
  QApplication::processEvents();
  ASSERT_EQ(tool().selected(), -1);
  QTest::mouseClick(dvr().vtkWidget(), Qt::LeftButton, Qt::ShiftModifier, at);
  QApplication::processEvents();
  EXPECT_TRUE(window->lastPick().has_value());
  EXPECT_LT(norm(tool().measurements().lines.at(0).pointsLps[0] - line.pointsLps[0]), 1e-12);
}

TEST_F(MeasureEditTest, ExportAfterADragWritesTheEditedPoints) {
  showCentralAxialSlice();
  tool().setKind(MeasureTool::Kind::Ruler);
  tool().placePoint(onSlice(kCentre + Vec3{-10, -5, 0}));
  tool().placePoint(onSlice(kCentre + Vec3{12, 6, 0}));
  tool().setKind(MeasureTool::Kind::Angle);
  for (const Vec3& p : {Vec3{20, 0.1, 3}, Vec3{0, 0, 1e-9}, Vec3{0, 20, -5}}) tool().placePoint(kCentre + p);
  tool().setKind(MeasureTool::Kind::None);
  const QPoint from = axial().lpsToWidget(tool().measurements().lines[0].pointsLps[1]).toPoint();
  drag(from, from + QPoint(31, -17));
  const markups::Document edited = tool().measurements();
  ASSERT_LT(norm(edited.lines[0].pointsLps[1] - axial().widgetToLps(from + QPoint(31, -17))), 1e-6);
  QTemporaryDir dir;
  const QString path = dir.path() + "/edited.mrk.json";
  QString error;
  ASSERT_TRUE(window->exportPicks(path, &error)) << error.toStdString();
  tool().clear();
  ASSERT_TRUE(window->openMarkups(path));
  const markups::Document& after = tool().measurements();
  ASSERT_EQ(after.lines.size(), 1u);
  ASSERT_EQ(after.angles.size(), 1u);
  for (int p = 0; p < 2; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(after.lines[0].pointsLps[size_t(p)][c], edited.lines[0].pointsLps[size_t(p)][c]);
  for (int p = 0; p < 3; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(after.angles[0].pointsLps[size_t(p)][c], edited.angles[0].pointsLps[size_t(p)][c]);
}

}  // namespace
