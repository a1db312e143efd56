// A traced curve and its control points drawn in a renderer whose world is LPS mm: in the 3D
// view as a tube with a sphere per control point, in a layer over the rendering (a curve
// traced inside an opaque vessel would otherwise be hidden by it); in an MPR pane as the parts of the curve
// within a slab about the slice plane, projected onto it, with the control points in that
// slab (the ones that can be dragged there) and a ring where the curve crosses the plane.
#pragma once
#include <vector>

#include <vtkSmartPointer.h>

#include "picking/polyline.h"

class vtkActor;
class vtkGlyph3D;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkTubeFilter;

namespace render {

// The part of segment ab within halfThicknessMm of the plane (point, unit normal), as the
// parameters t0 <= t1 along it (in [0, 1]); false when no part is.
bool segmentInSlab(const core::Vec3& a, const core::Vec3& b, const core::Vec3& planePoint, const core::Vec3& unitNormal,
                   double halfThicknessMm, double* t0, double* t1);
// The curve's pieces within halfThicknessMm of the plane (point, unit normal), clipped at
// the slab's faces and projected onto the plane; one polyline per piece.
std::vector<picking::Polyline> curveNearPlane(const picking::Polyline& curve, const core::Vec3& planePoint,
                                              const core::Vec3& unitNormal, double halfThicknessMm);
// Where the curve's segments cross the plane.
picking::Polyline curvePlaneCrossings(const picking::Polyline& curve, const core::Vec3& planePoint,
                                      const core::Vec3& unitNormal);

class CurveOverlay {
 public:
  enum class Style { Volume, Slice };
  // Adds its actors (hidden until setCurve) to the renderer, or for Volume to a renderer of
  // its own in the window's layer 1 sharing the renderer's camera.
  CurveOverlay(vtkRenderer* renderer, Style style);
  ~CurveOverlay();                                   // removes them
  CurveOverlay(const CurveOverlay&) = delete;
  CurveOverlay& operator=(const CurveOverlay&) = delete;

  void setCurve(const picking::Polyline& curve, const picking::Polyline& controlPoints);
  void clear();
  // Slice style: the plane and the unit direction towards the viewer (the overlay is lifted
  // that way so the image does not hide it); halfThicknessMm is the slab shown.
  void setPlane(const core::Vec3& pointLps, const core::Vec3& towardsViewer, double halfThicknessMm);
  // Sizes in mm: the tube's radius (Volume) and the control points' spheres.
  void setSizes(double lineRadiusMm, double pointRadiusMm);
  void setHighlighted(int controlIndex);  // drawn larger while dragged; -1 for none
  // The control points drawn now (Slice: those within the slab), their indices into setCurve's.
  const std::vector<int>& shownControlPoints() const { return shownIndices_; }

 private:
  void rebuild();

  vtkSmartPointer<vtkRenderer> renderer_;  // held: the pane may go first
  vtkSmartPointer<vtkRenderWindow> layerWindow_;  // Volume: the window renderer_ was added to
  Style style_;
  picking::Polyline curve_, control_;
  core::Vec3 planePoint_, towards_{0, 0, 1};
  double halfThicknessMm_ = 2, lineRadiusMm_ = 0.5, pointRadiusMm_ = 1.5;
  int highlighted_ = -1;
  std::vector<int> shownIndices_;
  vtkSmartPointer<vtkPolyData> lines_, points_, crossings_;
  vtkSmartPointer<vtkTubeFilter> tube_;
  vtkSmartPointer<vtkGlyph3D> glyphs_, crossingGlyphs_;
  vtkSmartPointer<vtkActor> lineActor_, pointActor_, crossingActor_;
};

}  // namespace render
