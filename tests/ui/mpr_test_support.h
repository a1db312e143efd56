// Shared helpers for the MPR pane tests (the QApplication: tests/support/gui_app.h): volumes whose values
// encode their LPS position, and the pixel -> LPS mapping computed from the camera alone.
#pragma once
#include <QEvent>
#include <QImage>
#include <QPoint>
#include <QPointF>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "io/volume.h"
#include "core/vec3.h"
#include "render/mpr_geometry.h"
#include "render/vtk_volume.h"
#include "tests/support/gui_app.h"

class vtkCamera;

namespace ui {
class MprView;
}

namespace mprtest {

// value(lps) = offset + dot(gradient, lps): trilinear reslicing reproduces it exactly, so
// any displayed value can be compared with the analytic truth.
struct LinearField {
  double offset = 1000;
  core::Vec3 gradient{10, 20, 40};
  double at(const core::Vec3& lps) const { return offset + dot(gradient, lps); }
};

// A float32 volume sampling field on the grid (io::Volume conventions, x fastest).
std::shared_ptr<const io::Volume> fieldVolume(const core::Grid& geometry, const LinearField& field,
                                               const std::string& modality = "MR");

core::Grid geometry(std::array<int64_t, 3> dims, core::Vec3 spacingMm,
                      const core::Mat3& direction, const core::Vec3& centreLps);

core::Mat3 rotation(const core::Vec3& axis, double degrees);
core::Mat3 multiply(const core::Mat3& a, const core::Mat3& b);

// A pane of the given plane, resized to widthPx x heightPx and shown; false in exposed when
// the window system never showed it (the caller asserts).
std::unique_ptr<ui::MprView> shownPane(render::PatientPlane plane, int widthPx, int heightPx, bool* exposed);

// Gives the pane a volume through the workstation's own zero-copy wrapper.
render::VtkVolume showVolume(ui::MprView& view, std::shared_ptr<const io::Volume> volume);

// The LPS point on the plane through pointOnPlaneLps (perpendicular to the view direction)
// seen at widget pixel p's centre, from the camera's parameters only (parallel projection).
core::Vec3 pixelToLps(vtkCamera* camera, int widthPx, int heightPx, const QPoint& p,
                         const core::Vec3& pointOnPlaneLps);

// The widget pixel whose centre shows lpsPoint (inverse of pixelToLps), as doubles.
QPointF lpsToPixel(vtkCamera* camera, int widthPx, int heightPx, const core::Vec3& lps);

// Grey (0..255) the W/L mapping gives a value: black at level - window/2, white at level + window/2.
double expectedGrey(double value, double window, double level);

// A rendered frame of the pane (forces a render), at device pixels.
QImage grabPane(ui::MprView& view);
// Writes the frame as PNG under the build folder's tests/ui/ and returns the path.
std::string saveScreenshot(const QImage& image, const std::string& name);

// Synthetic input events delivered like the window system's.
void sendMouse(ui::MprView& view, QEvent::Type type, const QPoint& p, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier);
void sendWheel(ui::MprView& view, const QPoint& p, int angleDeltaY, Qt::KeyboardModifiers modifiers = Qt::NoModifier);
void sendKey(ui::MprView& view, int key);
// A left drag: press at from, a move half-way and one at to (events processed between), release.
void sendLeftDrag(ui::MprView& view, const QPoint& from, const QPoint& to);

}  // namespace mprtest
