// The VTK side of one MPR pane: reslice pipeline (thin or slab), camera, crosshair with its
// rotation handles, and overlays. The pane's plane is any frame (right, up, towards the
// viewer) through the crosshair: a patient plane, a rotated (double-oblique) plane or the
// picked plane. Everything here is in LPS mm (VTK world) or device pixels; no Qt.
#pragma once
#include <array>
#include <string>

#include <vtkSmartPointer.h>

#include "core/vec3.h"
#include "render/mpr_geometry.h"
#include "render/plane_reslice.h"
#include "render/window_level.h"

class vtkActor;
class vtkActor2D;
class vtkImageActor;
class vtkImageData;
class vtkImageReslice;
class vtkMatrix4x4;
class vtkPoints;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;

namespace render {

class MprScene {
 public:
  explicit MprScene(PatientPlane plane);
  MprScene(const std::string& name, const Rgb& colour, const PlaneAxes& axes);
  ~MprScene();
  MprScene(const MprScene&) = delete;
  MprScene& operator=(const MprScene&) = delete;

  void attach(vtkRenderWindow* window);  // adds the image and overlay layers

  // image coordinates (mm, origin 0) -> LPS is modelToLps; grid is the same geometry in index form.
  // `rescale` maps the image's voxels to the values window/level is given in.
  void setVolume(vtkImageData* image, vtkMatrix4x4* modelToLps, const core::Grid& grid, double backgroundValue,
                 const picking::Rescale& rescale);
  void clearVolume();
  bool hasVolume() const { return hasVolume_; }

  void setCrosshair(const core::Vec3& crosshairLps);  // reslices the plane through it
  // Turns the plane (through the crosshair) to a new frame; refits the image extent.
  void setAxes(const PlaneAxes& axes);
  const PlaneAxes& axes() const { return axes_; }
  // The two crosshair lines; by default along the pane's right and up.
  void setCrossLines(const std::array<CrossLine, 2>& lines);
  const std::array<CrossLine, 2>& crossLines() const { return crossLineSpecs_; }
  void setRotationHandlesShown(bool shown);
  // Draft: pixels twice as coarse (a quarter of the reslicing), while a rotation handle is held.
  void setDraft(bool draft);
  // A slab about the plane (thickness 0: thin), kept while the plane moves.
  void setSlab(const Slab& slab);
  const Slab& slab() const { return slab_; }
  // The volume's extent along the pane's normal (the thickest useful slab), mm.
  double depthExtentMm() const;
  void setWindowLevel(const WindowLevel& windowLevel);
  void setTexts(const std::string& sliceText, const std::string& windowLevelText);
  // Whose study (top left, above the pane's name) and which study and series (top right,
  // above the W/L), one line per '\n'; UTF-8, already made safe to show by the caller.
  void setAnnotations(const std::string& patientText, const std::string& studyText);

  void resetView();
  void zoomBy(double factor);
  void panByPixels(double dxDevicePx, double dyDevicePxDown);
  void setDevicePixelRatio(double ratio) { devicePixelRatio_ = ratio; }
  // Camera, scale bar and font sizes for the current viewport. Runs at the start of every
  // render too, so a resize or a repaint by Qt refits.
  void updateForViewport();
  // Display point (device px, origin bottom-left, continuous) -> LPS on the slice plane.
  core::Vec3 displayToLps(double xDevicePx, double yDevicePxUp) const;

  vtkRenderer* renderer() const { return renderer_; }
  vtkImageData* sliceImage() const;
  vtkMatrix4x4* sliceToLps() const { return sliceToLps_; }
  std::array<std::string, 4> orientationLabels() const;  // left, right, top, bottom

 private:
  void buildOverlays();
  void updateExtent();
  void updateLetters();
  void updateHandles(double mmPerLogicalPx);
  void updateScaleBar(int widthPx, int heightPx, double devicePixelRatio);
  void updateCrossLines(double gapMm);  // half the central gap, in mm

  std::string name_;
  std::string patientText_, studyText_, windowLevelText_, sliceText_;
  bool compactTexts_ = false;
  void updateCornerTexts();
  Rgb colour_;
  picking::Rescale rescale_;  // the image's voxels -> values (window/level is in values)
  PlaneAxes axes_;
  std::array<CrossLine, 2> crossLineSpecs_;
  bool handlesShown_ = false;
  bool draft_ = false;
  Slab slab_;
  core::Grid grid_;
  double smallestSpacingMm_ = 1;
  bool negativeSlope_ = false;
  bool hasVolume_ = false;
  double depthMm_ = 0;  // dot(crosshair, towardsViewer): the plane's offset
  core::Vec3 crosshairLps_;
  std::array<double, 4> extentMm_{0, 0, 0, 0};  // in-plane bounds of the volume: uMin, uMax, vMin, vMax
  double diagonalMm_ = 1;
  double devicePixelRatio_ = 1;
  unsigned long startObserver_ = 0;
  double zoom_ = 1;
  double panRightMm_ = 0, panUpMm_ = 0;

  vtkSmartPointer<vtkRenderer> renderer_, overlay_;
  vtkSmartPointer<vtkImageReslice> reslice_;
  vtkSmartPointer<vtkMatrix4x4> lpsToImage_, sliceToLps_, resliceAxes_;
  vtkSmartPointer<vtkImageActor> imageActor_;
  vtkSmartPointer<vtkPoints> crossPoints_;
  vtkSmartPointer<vtkPolyData> crossLines_;
  vtkSmartPointer<vtkActor> crossActor_;
  vtkSmartPointer<vtkPoints> handlePoints_;
  vtkSmartPointer<vtkPolyData> handles_;
  vtkSmartPointer<vtkActor> handleActor_;
  std::array<vtkSmartPointer<vtkTextActor>, 4> letters_;
  std::array<vtkSmartPointer<vtkTextActor>, 3> cornerTexts_;  // name, W/L, slice
  vtkSmartPointer<vtkPoints> scalePoints_;
  vtkSmartPointer<vtkPolyData> scaleLines_;
  vtkSmartPointer<vtkActor2D> scaleActor_;
  vtkSmartPointer<vtkTextActor> scaleLabel_;
};

}  // namespace render
