// The ruler and angle tools, their dock and markups export/import in the real window
// (issue 14 part 4), on a sphere written as a real DICOM series on an oblique, anisotropic
// grid and opened through the loader. Truth: where each click's ray (built from the
// camera's own parameters, tests/ui/workstation_fixture) first meets the analytic sphere,
// and the analytic circle an axial slice cuts from it.
#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <cmath>
#include <iostream>

#include <vtkActor2DCollection.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTextActor.h>

#include "markups/markups_file.h"
#include "tests/ui/measure_fixture.h"
#include "ui/measure/measure_tool.h"
#include "ui/trace/trace_tool.h"
#include "ui/views/mpr_view.h"

namespace {

using core::Vec3;
using measuretest::kCentre;
using measuretest::kHalfVoxel;
using measuretest::kRadius;
using measuretest::measureLabels;
using measuretest::MeasureToolTest;
using ui::MeasureTool;

TEST_F(MeasureToolTest, RulerBetweenFrontPicksFromBothSidesMeasuresTheSphere) {
  tool().setKind(MeasureTool::Kind::Ruler);
  const QPoint centre = dvrCentre();
  const Vec3 front = clickDvrAt(centre + QPoint(3, -2));
  ASSERT_EQ(tool().pendingPoints().size(), 1u) << window->statusBar()->currentMessage().toStdString();
  EXPECT_LT(norm(tool().pendingPoints()[0] - front), kHalfVoxel);
  turnCamera(180, 0);  // the same sphere seen from behind
  const Vec3 back = clickDvrAt(centre + QPoint(-4, 5));
  ASSERT_EQ(tool().measurements().lines.size(), 1u);
  const markups::Line& line = tool().measurements().lines[0];
  EXPECT_LT(norm(line.pointsLps[1] - back), kHalfVoxel);
  // Against the analytic chord between the two rays' surface points (about the diameter).
  EXPECT_NEAR(line.lengthMm(), norm(back - front), kHalfVoxel);
  std::cout << "ruler " << line.lengthMm() << " mm, analytic " << norm(back - front) << " mm, ends off by "
            << norm(line.pointsLps[0] - front) << " and " << norm(line.pointsLps[1] - back) << " mm\n";
  EXPECT_GT(line.lengthMm(), 2 * kRadius - 1.0);
  EXPECT_EQ(line.name, "L-1");
  // A click-to-slice did not happen: the tool took the clicks.
  EXPECT_FALSE(window->lastPick().has_value());
  auto* table = window->findChild<QTableWidget*>("measurementsTable");
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->rowCount(), 1);
  EXPECT_EQ(table->item(0, 1)->text(), QString("%1 mm").arg(line.lengthMm(), 0, 'f', 1));
  saveArtifact("ruler_dvr");
}

TEST_F(MeasureToolTest, AngleOfThreeSurfacePicksIsTheGeometrys) {
  tool().setKind(MeasureTool::Kind::Angle);
  const QPoint centre = dvrCentre();
  std::vector<Vec3> truth;
  truth.push_back(clickDvrAt(centre));
  turnCamera(90, 0);
  truth.push_back(clickDvrAt(centre));  // the vertex
  turnCamera(0, 70);
  truth.push_back(clickDvrAt(centre + QPoint(10, 0)));
  ASSERT_EQ(tool().measurements().angles.size(), 1u) << window->statusBar()->currentMessage().toStdString();
  const markups::Angle& angle = tool().measurements().angles[0];
  const double expected = markups::Angle{"truth", {truth[0], truth[1], truth[2]}}.angleDeg();
  EXPECT_NEAR(angle.angleDeg(), expected, 1.0);
  std::cout << "angle " << angle.angleDeg() << " deg, analytic " << expected << " deg\n";
  EXPECT_GT(expected, 30.0);  // a real angle, not a degenerate one
  saveArtifact("angle_dvr");
}

TEST_F(MeasureToolTest, RulerAcrossTheAxialSliceMeasuresTheCircleItCuts) {
  hideVolume();
  ui::MprView& axial = *window->mprView(render::PatientPlane::Axial);
  // Through the crosshair at 12 mm above the centre: a circle of radius sqrt(r^2 - 12^2).
  window->mprView(render::PatientPlane::Axial)->setCrosshair(kCentre + Vec3{0, 0, 12});
  QApplication::processEvents();
  vtkMatrix4x4* m = axial.sliceToLps();
  const double z = m->GetElement(2, 3);  // the slice actually shown (on a voxel plane)
  const double rho = std::sqrt(kRadius * kRadius - (z - kCentre.z) * (z - kCentre.z));
  tool().setKind(MeasureTool::Kind::Ruler);
  const Vec3 left = kCentre + Vec3{rho, 0, z - kCentre.z}, right = kCentre + Vec3{-rho, 0, z - kCentre.z};
  QTest::mouseClick(axial.vtkWidget(), Qt::LeftButton, Qt::NoModifier, mprPixel(axial, left));
  QTest::mouseClick(axial.vtkWidget(), Qt::LeftButton, Qt::NoModifier, mprPixel(axial, right));
  QApplication::processEvents();
  ASSERT_EQ(tool().measurements().lines.size(), 1u);
  const markups::Line& line = tool().measurements().lines[0];
  // A click lands on a pixel: the pane's mm per pixel bounds the error at each end.
  const double mmPerPx = 2 * axial.renderer()->GetActiveCamera()->GetParallelScale() / axial.vtkWidget()->height();
  EXPECT_NEAR(line.lengthMm(), 2 * rho, std::max(kHalfVoxel, 1.5 * mmPerPx));
  std::cout << "axial ruler " << line.lengthMm() << " mm, analytic chord " << 2 * rho << " mm, " << mmPerPx << " mm/px\n";
  for (const Vec3& p : line.pointsLps) EXPECT_NEAR(p.z, z, 1e-6);  // on the slice
  // The clicks placed points only: the crosshair stayed.
  EXPECT_NEAR(axial.crosshair().z, kCentre.z + 12, 1.0);
  saveArtifact("ruler_mpr");
  // Shown where it lies (axial; coronal through the centre) and where it crosses (sagittal);
  // gone from the axial pane once its slice moves 10 mm away.
  window->renderAll();
  QApplication::processEvents();
  ui::MprView& coronal = *window->mprView(render::PatientPlane::Coronal);
  ui::MprView& sagittal = *window->mprView(render::PatientPlane::Sagittal);
  EXPECT_EQ(measureLabels(axial.vtkWidget()), QStringList{"L-1  " + QString::number(line.lengthMm(), 'f', 1) + " mm"});
  EXPECT_EQ(measureLabels(coronal.vtkWidget()).size(), 1);
  EXPECT_EQ(measureLabels(sagittal.vtkWidget()).size(), 1);
  EXPECT_EQ(measureLabels(window->dvrView()->vtkWidget()).size(), 1);
  axial.setCrosshair(kCentre + Vec3{0, 0, 22});
  QApplication::processEvents();
  EXPECT_TRUE(measureLabels(axial.vtkWidget()).isEmpty());
  EXPECT_EQ(measureLabels(sagittal.vtkWidget()).size(), 1);
}

TEST_F(MeasureToolTest, DockSelectionMovesTheCrosshairsAndDeleteRemoves) {
  hideVolume();
  tool().setKind(MeasureTool::Kind::Ruler);
  tool().placePoint(kCentre + Vec3{-10, 0, 5});
  tool().placePoint(kCentre + Vec3{10, 4, 5});
  tool().setKind(MeasureTool::Kind::Angle);
  for (const Vec3& p : {Vec3{20, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 20, 0}}) tool().placePoint(kCentre + p);
  auto* table = window->findChild<QTableWidget*>("measurementsTable");
  ASSERT_EQ(table->rowCount(), 2);
  EXPECT_EQ(table->item(1, 1)->text(), QString("90.0\u00b0"));
  table->selectRow(0);
  QApplication::processEvents();
  const Vec3 middle = kCentre + Vec3{0, 2, 5};
  for (auto plane : {render::PatientPlane::Axial, render::PatientPlane::Coronal, render::PatientPlane::Sagittal})
    EXPECT_LT(norm(window->mprView(plane)->crosshair() - middle), 1e-9);
  window->findChild<QPushButton*>("deleteMeasurementButton")->click();
  QApplication::processEvents();
  ASSERT_EQ(table->rowCount(), 1);
  EXPECT_EQ(table->item(0, 0)->text(), "A-1");
  EXPECT_TRUE(tool().measurements().lines.empty());
}

TEST_F(MeasureToolTest, RulerAngleAndTraceAreOneToolAtATime) {
  hideVolume();
  QAction* trace = window->traceTool()->toolAction();
  trace->trigger();
  ASSERT_TRUE(trace->isChecked());
  tool().rulerAction()->trigger();
  EXPECT_EQ(tool().kind(), MeasureTool::Kind::Ruler);
  EXPECT_FALSE(trace->isChecked());
  tool().angleAction()->trigger();
  EXPECT_EQ(tool().kind(), MeasureTool::Kind::Angle);
  EXPECT_FALSE(tool().rulerAction()->isChecked());
  tool().placePoint(kCentre);
  trace->trigger();
  EXPECT_TRUE(trace->isChecked());
  EXPECT_EQ(tool().kind(), MeasureTool::Kind::None);
  EXPECT_TRUE(tool().pendingPoints().empty());
  EXPECT_FALSE(tool().angleAction()->isChecked());
}

TEST_F(MeasureToolTest, ExportThenOpenGivesBackEveryMeasurementExactly) {
  window->clickDvr(dvrCentre());  // a pick, exported as a point
  ASSERT_TRUE(window->lastPick() && window->lastPick()->result.hit);
  tool().setKind(MeasureTool::Kind::Ruler);
  tool().placePoint({1.0 / 3, -2.0 / 7, 40.125});
  tool().placePoint({-12.5, 30.0000001, 41});
  tool().setKind(MeasureTool::Kind::Angle);
  for (const Vec3& p : {Vec3{20, 0.1, 3}, Vec3{0, 0, 1e-9}, Vec3{0, 20, -5}}) tool().placePoint(p);
  tool().setKind(MeasureTool::Kind::None);
  const markups::Document before = tool().measurements();
  QTemporaryDir dir;
  const QString path = dir.path() + "/session.mrk.json";
  QString error;
  ASSERT_TRUE(window->exportPicks(path, &error)) << error.toStdString();
  tool().clear();
  ASSERT_TRUE(window->openMarkups(path));
  const markups::Document& after = tool().measurements();
  ASSERT_EQ(after.lines.size(), 1u);
  ASSERT_EQ(after.angles.size(), 1u);
  EXPECT_EQ(after.lines[0].name, before.lines[0].name);
  for (int p = 0; p < 2; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(after.lines[0].pointsLps[size_t(p)][c], before.lines[0].pointsLps[size_t(p)][c]);
  for (int p = 0; p < 3; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(after.angles[0].pointsLps[size_t(p)][c], before.angles[0].pointsLps[size_t(p)][c]);
  // The file holds the pick too, as Slicer reads it.
  EXPECT_EQ(markups::readMarkupsFile(path.toStdString()).points.size(), 1u);
  EXPECT_EQ(window->findChild<QTableWidget*>("measurementsTable")->rowCount(), 2);
}

TEST_F(MeasureToolTest, ABadFileShowsTheDialogAndChangesNothing) {
  hideVolume();
  tool().setKind(MeasureTool::Kind::Ruler);
  tool().placePoint(kCentre);
  tool().placePoint(kCentre + Vec3{0, 0, 10});
  const markups::Document before = tool().measurements();
  QTemporaryDir dir;
  const auto write = [&](const char* name, const QByteArray& text) {
    QFile f(dir.path() + "/" + name);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return f.fileName();
  };
  const QByteArray schema = R"("@schema": "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.3.json#")";
  const QString files[] = {
      write("tf.json", R"({"name": "ct-bone", "scalar_opacity": [[0, 0]]})"),
      write("ijk.mrk.json", "{" + schema + R"(, "markups": [{"type": "Line", "coordinateSystem": "IJK", "controlPoints": [{"position": [1, 2, 3]}, {"position": [4, 5, 6]}]}]})"),
      // A good ruler before a broken angle: nothing of the file is taken.
      write("half.mrk.json", "{" + schema + R"(, "markups": [{"type": "Line", "controlPoints": [{"position": [1, 2, 3]}, {"position": [4, 5, 6]}]}, {"type": "Angle", "controlPoints": [{"position": [1, 2, 3]}]}]})"),
      dir.path() + "/absent.mrk.json"};
  for (const QString& file : files) {
    EXPECT_FALSE(window->openMarkups(file)) << file.toStdString();
    QMessageBox* shown = nullptr;
    for (QMessageBox* box : window->findChildren<QMessageBox*>("markupsErrorDialog"))
      if (box->isVisible()) shown = box;
    ASSERT_NE(shown, nullptr) << file.toStdString();
    EXPECT_TRUE(shown->text().contains(QFileInfo(file).fileName())) << shown->text().toStdString();
    shown->close();
    QApplication::processEvents();
    ASSERT_EQ(tool().measurements().lines.size(), 1u);
    EXPECT_TRUE(tool().measurements().angles.empty());
    for (int p = 0; p < 2; ++p)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(tool().measurements().lines[0].pointsLps[size_t(p)][c], before.lines[0].pointsLps[size_t(p)][c]);
  }
  EXPECT_TRUE(window->lastPick() == std::nullopt);
}

}  // namespace
