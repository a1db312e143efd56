// The 3D pane: GPU ray-cast DVR of the series's scene, the view-aligned slice, and an
// orientation cube. Mouse: left-drag rotates, right-drag zooms, middle-drag (or Shift+left)
// pans, wheel zooms; a left click without drag emits clicked() for click-to-slice. While a
// slice is shown, the wheel, PageUp/PageDown and Up/Down move it along its normal and
// Shift+left-drag drags it (sliceMoved()). R resets the camera; double-click maximises.
// While the camera is dragged, or a transfer function or window/level is being edited
// (Redraw::Interactive), the DVR draws at VTK's interactive level of detail and refines to the
// full-quality still frame kRefineDelayMs after the last such change: never left coarse.
#pragma once
#include <QPoint>
#include <QPointF>
#include <QWidget>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "picking/ray.h"
#include "picking/scene.h"

class QTimer;
class QVTKOpenGLNativeWidget;
class vtkObject;
class vtkRenderer;

namespace render {
class ViewSlice;
struct Slab;
struct SlicePlane;
}

namespace ui {

struct OpenSeries;
class DvrView : public QWidget {
  Q_OBJECT
 public:
  explicit DvrView(QWidget* parent = nullptr);
  ~DvrView() override;

  // Still: the full-quality frame at once. Interactive: one of a run of edits (an opacity
  // drag, a preset scrub, a window/level drag) drawn at the level of detail, the still frame
  // following kRefineDelayMs after the last one.
  enum class Redraw { Still, Interactive };
  static constexpr int kRefineDelayMs = 300;

  void setSeries(std::shared_ptr<const OpenSeries> series);  // frames the camera, hides the slice
  void clearSeries();
  void applyScene(const picking::Scene& scene, Redraw redraw = Redraw::Still);  // after any scene change
  void resetCamera();  // patient seen from the front (anterior), superior up

  void setVolumeShown(bool shown);
  bool volumeShown() const;

  void showSlice(const core::Vec3& pointLps, const core::Vec3& normalLps);
  void showSlice(const render::SlicePlane& plane);  // the picked plane (render/pick_slab.h)
  void moveSliceTo(const core::Vec3& pointLps);  // keeps the normal
  void hideSlice();
  const render::ViewSlice& slice() const;
  void setSliceWindowLevel(double window, double level, Redraw redraw = Redraw::Still);
  void setSliceSlab(const render::Slab& slab);  // the picked pane's slab, drawn in 3D too
  // Corner annotations: whose study (top left) and which study and series (top right), one
  // line per '\n', UTF-8 already made safe to show. Drawn with the next render.
  void setAnnotations(const std::string& patientText, const std::string& studyText);
  std::array<std::string, 2> annotations() const;  // all their lines (a narrow view draws fewer)

  // The viewing direction (unit, from the camera towards the focal point).
  core::Vec3 viewDirection() const;
  // The ray under a point in logical widget pixels; false outside the view.
  bool rayAt(const QPointF& logicalPos, picking::Ray& ray) const;

  void render();
  // The full-quality frame now, ending an edit's level of detail (screenshots, renderAll).
  void renderStill() { redraw(Redraw::Still); }
  // The still frame now if an edit left the level of detail on (what the refine timer does;
  // the end of an opacity drag calls it).
  void refine();
  // While held, render() only notes that a frame is due; the release draws it, once. Opening a
  // series sets up every tool and several redraw the 3D view: one frame for all of them.
  void holdRenders(bool hold);
  vtkRenderer* renderer() const;
  QVTKOpenGLNativeWidget* vtkWidget() const { return vtkWidget_; }
  // Duration of the last render of this view, in seconds (for the benchmark).
  double lastRenderSeconds() const;

 signals:
  void clicked(const QPointF& logicalPos);
  void sliceMoved(const core::Vec3& pointLps);
  void maximiseToggled();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool handleMouse(QEvent* event);
  bool handleKey(QEvent* event);
  void stepSlice(double slices);
  void onInteraction(vtkObject* caller, unsigned long event, void* data);  // drag LOD on/off
  void redraw(Redraw how);
  void renderInteractive();  // the level of detail on, rendered, the refine timer restarted
  void setEditLod(bool on);
  double mmPerLogicalPixel() const;
  void fitAnnotations();

  QVTKOpenGLNativeWidget* vtkWidget_ = nullptr;
  struct Vtk;  // render window, renderer, orientation cube, DVR pipeline, slice
  std::unique_ptr<Vtk> vtk_;
  std::shared_ptr<const OpenSeries> series_;
  // Click detection: a press and release closer than kClickSlopPx is a click.
  QPoint pressPos_;
  bool pressed_ = false, dragged_ = false, draggingSlice_ = false, ignoreRelease_ = false;
  bool rendersHeld_ = false, renderDue_ = false;
  QPoint lastPos_;
  // The level of detail: while the camera is dragged (VTK's interaction events) and while an
  // edit's refine timer runs.
  bool cameraDragging_ = false, editLod_ = false;
  QTimer* refineTimer_ = nullptr;
};

}  // namespace ui
