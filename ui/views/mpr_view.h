// One MPR pane: a plane through the crosshair, resliced from the volume with linear
// interpolation, thin or as a MIP/MinIP/mean slab, with orientation letters, a scale bar,
// slice number/position, W/L text and the linked crosshair. The plane is any frame (right,
// up, towards the viewer): a patient plane in radiological convention (axial, coronal,
// sagittal), a rotated double-oblique plane (ui/views/oblique_mpr.h turns it) or the picked plane.
// VTK world coordinates are LPS millimetres. Interaction (see docs/mpr.md): wheel, PageUp/
// PageDown and Up/Down step one slice; left-drag window/level; left click or Shift+move set
// the crosshair; right-drag or Ctrl+wheel zoom; middle-drag pan; double-click maximises; keys 1..4 pick the
// CT presets brain, bone, lung, abdomen, 0 the data's default; R resets the view; S cycles
// the slab mode, ] and [ thicken and thin the slab.
#pragma once
#include <QPoint>
#include <QPointF>
#include <QWidget>
#include <array>
#include <memory>
#include <string>

#include "core/grid.h"
#include "core/vec3.h"
#include "io/volume.h"
#include "render/mpr_geometry.h"
#include "render/plane_reslice.h"
#include "render/window_level.h"

class QVTKOpenGLNativeWidget;
class vtkImageData;
class vtkMatrix4x4;
class vtkRenderer;

namespace render {
class MprScene;  // the VTK pipeline and overlays of one pane (render/mpr_scene.h)
}

namespace ui {

class MprView : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kClickSlopPx = 3;  // a press and release closer than this is a click, not a drag

  explicit MprView(render::PatientPlane plane, QWidget* parent = nullptr);
  // A pane that is no patient plane (the picked plane): it starts axial, "next slice" moves
  // away from the viewer (as in the 3D view), and setFrame gives it its plane.
  explicit MprView(const std::string& name, QWidget* parent = nullptr);
  ~MprView() override;

  // image: the volume's voxels wrapped without copy (spacing set, origin 0); modelToLps maps
  // image coordinates (mm) to LPS: [direction | origin]. The pane keeps the volume and the
  // image alive (the reslice holds the image); the matrix is copied.
  // Centres the crosshair, fits the view and applies the data's default window/level.
  void setVolume(vtkImageData* image, vtkMatrix4x4* modelToLps, std::shared_ptr<const io::Volume> volume);
  void clearVolume();
  bool hasVolume() const;
  const core::Grid& grid() const { return grid_; }  // the volume's, while hasVolume()

  // Moves this pane's slice to contain the point and draws the cross there. Emits nothing.
  void setCrosshair(const core::Vec3& lps);
  core::Vec3 crosshair() const;

  void setWindowLevel(double window, double level);
  render::WindowLevel windowLevel() const;

  // The plane's frame through the crosshair: right, up and towards the viewer (right x up),
  // unit and orthogonal. Emits planeChanged.
  void setFrame(const render::PlaneAxes& axes);
  render::PlaneAxes frame() const;
  // The unit direction "next slice" moves along: the frame's normal (superior, anterior,
  // left for the patient planes at rest; away from the viewer for the picked plane).
  core::Vec3 scrollDirection() const;
  void setCrossLines(const std::array<render::CrossLine, 2>& lines);
  std::array<render::CrossLine, 2> crossLines() const;
  void setRotationHandlesShown(bool shown);
  // Half-resolution image while a handle drag turns the plane (render::MprScene::setDraft).
  void setDraft(bool draft);

  // Slab about the plane; a thickness beyond the volume's extent along the normal is
  // clamped to it (slabClamped(), and the slice text says so). Emits nothing.
  void setSlab(const render::Slab& slab);
  render::Slab slab() const;
  bool slabClamped() const { return slabClamped_; }

  void resetView();  // fit the whole volume, zoom 1, no pan
  render::PatientPlane plane() const;  // the patient plane the pane was made for (rest frame)
  QVTKOpenGLNativeWidget* vtkWidget() const;

  // Inspection, for the status bar, the main window and tests.
  double sliceStepMm() const;                   // one slice along render::sliceScrollDirection(plane())
  vtkImageData* sliceImage() const;             // the resliced 2D image, in plane coordinates
  vtkMatrix4x4* sliceToLps() const;             // plane coordinates (mm) -> LPS
  vtkRenderer* renderer() const;                // its camera maps pixels to LPS
  std::array<std::string, 4> orientationLabels() const;  // left, right, top, bottom edge
  std::string sliceText() const;                // e.g. "Slice 12/40\nS 5.0 mm"
  // Corner annotations above the pane's name (top left) and its W/L (top right): whose
  // study and which series, one line per '\n', UTF-8 already made safe to show.
  void setAnnotations(const std::string& patientText, const std::string& studyText);
  std::array<std::string, 2> annotations() const { return annotations_; }  // all their lines
  core::Vec3 widgetToLps(const QPoint& widgetPos) const;  // on the slice plane
  QPointF lpsToWidget(const core::Vec3& lps) const;        // logical pixels, continuous

 signals:
  void crosshairMoved(const core::Vec3& lps);  // the user moved the crosshair (others follow)
  void sliceChanged(const core::Vec3& lps);    // the user scrolled: crosshair moved along the normal
  void cursorMoved(const core::Vec3& lps, bool inside, std::array<int, 3> ijk, double value);
  void cursorLeft();  // the mouse left the pane: no position to show
  void windowLevelChanged(double window, double level);
  void maximiseToggled();  // double-click
  void slabChanged();      // setSlab: the keys, the Slab dock or slab from pick
  // The slice plane moved or turned, by the user or by a call (setVolume, setCrosshair, ...):
  // overlays drawn in the pane (rulers, curves) redraw their cut with the new plane.
  void planeChanged();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void buildWidget();
  void stepSlices(int slices);
  void changeSlabByUser(const render::Slab& slab);
  void render();
  void updateTexts();
  bool handleMouse(QEvent* event);
  bool handleKey(QEvent* event);
  void drag(const QPoint& pos, Qt::KeyboardModifiers modifiers);
  void moveCrosshairTo(const QPoint& widgetPos);
  void reportCursor(const QPoint& widgetPos);

  render::PatientPlane plane_;
  std::array<std::string, 2> annotations_;
  double scrollSign_ = 1;  // scrollDirection() = scrollSign_ * (away from the viewer)
  bool slabClamped_ = false;
  render::Slab requestedSlab_;  // as asked for: a turn may allow more of it than the last clamp
  QVTKOpenGLNativeWidget* vtkWidget_ = nullptr;
  std::unique_ptr<render::MprScene> scene_;
  std::shared_ptr<const io::Volume> volume_;
  core::Grid grid_;
  double scalarSpan_ = 1;  // data range, the W/L drag sensitivity
  core::Vec3 crosshairLps_;
  render::WindowLevel windowLevel_;
  render::WindowLevel defaultWindowLevel_;
  // Mouse gesture state.
  Qt::MouseButton dragButton_ = Qt::NoButton;
  QPoint pressPos_, lastPos_;
  bool dragged_ = false;
  render::WindowLevel pressWindowLevel_;
  int wheelAccumulator_ = 0;
  bool renderPending_ = false;
};

}  // namespace ui
