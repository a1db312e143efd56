// The workstation GUI tests' common ground (the QApplication: tests/support/gui_app.h): an analytic phantom
// (a uniform sphere in air, written as a real DICOM series and loaded through the GUI), and
// the click ray computed from the camera's parameters alone, independent of render/pick_camera.
#pragma once
#include <QPoint>
#include <QPointF>
#include <QString>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include "phantom/voxelize.h"
#include "picking/ray.h"
#include "picking/transfer_function.h"
#include "tests/support/gui_app.h"
#include "ui/loading/open_series.h"
#include "ui/main_window.h"
#include "ui/views/dvr_view.h"

namespace wstest {

// The sphere the tests click: 500 HU in -1000 HU air.
struct SphereTruth {
  core::Vec3 centreLps{12, -20, 35};
  double radiusMm = 30;
};
const SphereTruth kSphere{};

// 64 x 56 x 48 voxels of 1.5 x 1.5 x 2 mm, centred on the sphere.
core::Grid sphereGrid();
phantom::Voxels sphereVoxels();
// The series written once per test binary; "" when it could not be written.
QString sphereSeriesFolder();

// Faint uniform opacity (0.01 per mm at 500 HU): the ray crosses the whole sphere, so the
// WYSIWYP centre is the middle of the chord and the front is the sphere's surface.
picking::TransferFunction faintTf();

// The ray through the centre of the device pixel under logical widget point p, built from
// vtkCamera's position, focal point, view up and vertical view angle.
picking::Ray cameraRay(ui::DvrView& view, const QPointF& logical);
// Where a ray first enters the sphere and the point of the ray nearest its centre.
core::Vec3 sphereEntry(const picking::Ray& ray);
core::Vec3 nearestToCentre(const picking::Ray& ray);
// Millimetres one device pixel spans at the focal plane.
double mmPerDevicePixel(ui::DvrView& view);

class WorkstationTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  // Opens the generated series through File > Open's code path and waits for it.
  void openSphereSeries();
  QPoint dvrCentre() const;
  void click(const QPoint& logical);
  void saveArtifact(const QString& name);

  std::unique_ptr<ui::MainWindow> window;
};

bool waitFor(const std::function<bool()>& condition, int timeoutMs);

// A segment grow or edit runs on the segment tool's worker: waits (the event loop running)
// until its result has been committed or discarded. false: still running after timeoutMs.
bool waitForSegmentEdit(ui::MainWindow& window, int timeoutMs = 60000);
// The surfaces and quantities of masks no edit made (undo, redo, a session, a stroke's end) are
// derived on the segment tool's worker: waits until none is being derived.
bool waitForSegmentsDerived(ui::MainWindow& window, int timeoutMs = 60000);

}  // namespace wstest
