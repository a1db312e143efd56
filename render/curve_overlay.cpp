#include "render/curve_overlay.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDiskSource.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>
#include <algorithm>
#include <cmath>

namespace render {

using core::Vec3;

bool segmentInSlab(const Vec3& a, const Vec3& b, const Vec3& planePoint, const Vec3& n, double h, double* t0,
                   double* t1) {
  const double da = dot(a - planePoint, n), db = dot(b - planePoint, n);
  *t0 = 0;
  *t1 = 1;
  if (da == db) return std::abs(da) <= h;
  double ta = (-h - da) / (db - da), tb = (h - da) / (db - da);  // where |d| = h
  if (ta > tb) std::swap(ta, tb);
  *t0 = std::max(0.0, ta);
  *t1 = std::min(1.0, tb);
  return *t0 <= *t1;
}

std::vector<picking::Polyline> curveNearPlane(const picking::Polyline& curve, const Vec3& planePoint,
                                              const Vec3& n, double h) {
  std::vector<picking::Polyline> pieces;
  picking::Polyline piece;
  const auto flush = [&] {
    if (piece.size() >= 2) pieces.push_back(piece);
    piece.clear();
  };
  const auto project = [&](const Vec3& p) { return p - dot(p - planePoint, n) * n; };
  for (size_t i = 0; i + 1 < curve.size(); ++i) {
    const Vec3 a = curve[i], b = curve[i + 1];
    double t0 = 0, t1 = 1;
    if (!segmentInSlab(a, b, planePoint, n, h, &t0, &t1)) {
      flush();
      continue;
    }
    const Vec3 p0 = project(a + t0 * (b - a)), p1 = project(a + t1 * (b - a));
    if (t0 > 0) flush();  // entered the slab inside the segment: a new piece
    if (piece.empty()) piece.push_back(p0);
    piece.push_back(p1);
    if (t1 < 1) flush();
  }
  flush();
  return pieces;
}

picking::Polyline curvePlaneCrossings(const picking::Polyline& curve, const Vec3& planePoint, const Vec3& n) {
  picking::Polyline out;
  for (size_t i = 0; i + 1 < curve.size(); ++i) {
    const double da = dot(curve[i] - planePoint, n), db = dot(curve[i + 1] - planePoint, n);
    if ((da < 0) != (db < 0) || (da == 0 && i == 0)) {
      const double t = da == db ? 0 : da / (da - db);
      out.push_back(curve[i] + t * (curve[i + 1] - curve[i]));
    }
  }
  return out;
}

namespace {
vtkSmartPointer<vtkActor> actorFor(vtkAlgorithmOutput* port, vtkPolyData* data, double r, double g, double b) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  if (port) mapper->SetInputConnection(port);
  else mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->VisibilityOff();
  actor->PickableOff();
  return actor;
}
}  // namespace

CurveOverlay::CurveOverlay(vtkRenderer* renderer, Style style)
    : renderer_(style == Style::Volume ? vtkSmartPointer<vtkRenderer>::New() : vtkSmartPointer<vtkRenderer>(renderer)),
      style_(style),
      lines_(vtkSmartPointer<vtkPolyData>::New()),
      points_(vtkSmartPointer<vtkPolyData>::New()),
      crossings_(vtkSmartPointer<vtkPolyData>::New()),
      glyphs_(vtkSmartPointer<vtkGlyph3D>::New()),
      crossingGlyphs_(vtkSmartPointer<vtkGlyph3D>::New()) {
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  sphere->SetRadius(1.0);
  glyphs_->SetSourceConnection(sphere->GetOutputPort());
  glyphs_->SetInputData(points_);
  glyphs_->SetScaleModeToScaleByScalar();
  glyphs_->OrientOff();
  if (style_ == Style::Volume) {
    layerWindow_ = renderer->GetRenderWindow();
    renderer_->SetLayer(1);
    renderer_->InteractiveOff();
    renderer_->SetActiveCamera(renderer->GetActiveCamera());
    if (layerWindow_->GetNumberOfLayers() < 2) layerWindow_->SetNumberOfLayers(2);
    layerWindow_->AddRenderer(renderer_);
    tube_ = vtkSmartPointer<vtkTubeFilter>::New();
    tube_->SetInputData(lines_);
    tube_->SetNumberOfSides(10);
    tube_->CappingOn();
    lineActor_ = actorFor(tube_->GetOutputPort(), nullptr, 1.0, 0.55, 0.1);
  } else {
    lineActor_ = actorFor(nullptr, lines_, 1.0, 0.6, 0.1);
    lineActor_->GetProperty()->SetLineWidth(2.0f);
    lineActor_->GetProperty()->LightingOff();
    // A ring (a flat disc with a hole) where the curve pierces the slice.
    auto ring = vtkSmartPointer<vtkDiskSource>::New();
    ring->SetInnerRadius(0.7);
    ring->SetOuterRadius(1.0);
    ring->SetCircumferentialResolution(32);
    crossingGlyphs_->SetSourceConnection(ring->GetOutputPort());
    crossingGlyphs_->SetInputData(crossings_);
    crossingGlyphs_->SetVectorModeToUseNormal();
    crossingGlyphs_->OrientOn();
    crossingActor_ = actorFor(crossingGlyphs_->GetOutputPort(), nullptr, 0.3, 1.0, 0.4);
    crossingActor_->GetProperty()->LightingOff();
    renderer_->AddActor(crossingActor_);
  }
  pointActor_ = actorFor(glyphs_->GetOutputPort(), nullptr, 1.0, 0.95, 0.2);
  renderer_->AddActor(lineActor_);
  renderer_->AddActor(pointActor_);
}

CurveOverlay::~CurveOverlay() {
  renderer_->RemoveActor(lineActor_);
  renderer_->RemoveActor(pointActor_);
  if (crossingActor_) renderer_->RemoveActor(crossingActor_);
  if (layerWindow_) layerWindow_->RemoveRenderer(renderer_);
}

void CurveOverlay::setCurve(const picking::Polyline& curve, const picking::Polyline& controlPoints) {
  curve_ = curve;
  control_ = controlPoints;
  rebuild();
}

void CurveOverlay::clear() { setCurve({}, {}); }

void CurveOverlay::setPlane(const Vec3& pointLps, const Vec3& towardsViewer, double halfThicknessMm) {
  planePoint_ = pointLps;
  towards_ = core::normalized(towardsViewer);
  halfThicknessMm_ = halfThicknessMm;
  rebuild();
}

void CurveOverlay::setSizes(double lineRadiusMm, double pointRadiusMm) {
  lineRadiusMm_ = lineRadiusMm;
  pointRadiusMm_ = pointRadiusMm;
  rebuild();
}

void CurveOverlay::setHighlighted(int controlIndex) {
  highlighted_ = controlIndex;
  rebuild();
}

void CurveOverlay::rebuild() {
  const bool slice = style_ == Style::Slice;
  // Lifted towards the viewer so the slice image (at depth 0) does not cover the overlay.
  const Vec3 lift = slice ? (pointRadiusMm_ + 0.5) * towards_ : Vec3{};
  const auto project = [&](const Vec3& p) { return slice ? p - dot(p - planePoint_, towards_) * towards_ + lift : p; };

  std::vector<picking::Polyline> pieces;
  if (slice) pieces = curveNearPlane(curve_, planePoint_, towards_, halfThicknessMm_);
  else if (curve_.size() >= 2) pieces = {curve_};
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const picking::Polyline& piece : pieces) {
    cells->InsertNextCell(static_cast<vtkIdType>(piece.size()));
    for (const Vec3& p : piece) cells->InsertCellPoint(pts->InsertNextPoint(p.x + lift.x, p.y + lift.y, p.z + lift.z));
  }
  lines_->Initialize();
  lines_->SetPoints(pts);
  lines_->SetLines(cells);
  if (tube_) tube_->SetRadius(lineRadiusMm_);

  shownIndices_.clear();
  auto cp = vtkSmartPointer<vtkPoints>::New();
  auto scale = vtkSmartPointer<vtkDoubleArray>::New();
  for (size_t i = 0; i < control_.size(); ++i) {
    if (slice && std::abs(dot(control_[i] - planePoint_, towards_)) > halfThicknessMm_) continue;
    const Vec3 p = project(control_[i]);
    cp->InsertNextPoint(p.x, p.y, p.z);
    scale->InsertNextValue(pointRadiusMm_ * (static_cast<int>(i) == highlighted_ ? 1.6 : 1.0));
    shownIndices_.push_back(static_cast<int>(i));
  }
  points_->Initialize();
  points_->SetPoints(cp);
  points_->GetPointData()->SetScalars(scale);

  if (slice) {
    auto xp = vtkSmartPointer<vtkPoints>::New();
    auto normals = vtkSmartPointer<vtkDoubleArray>::New();
    normals->SetNumberOfComponents(3);
    for (const Vec3& p : curvePlaneCrossings(curve_, planePoint_, towards_)) {
      xp->InsertNextPoint(p.x + lift.x, p.y + lift.y, p.z + lift.z);
      normals->InsertNextTuple3(towards_.x, towards_.y, towards_.z);
    }
    crossings_->Initialize();
    crossings_->SetPoints(xp);
    crossings_->GetPointData()->SetNormals(normals);
    crossingGlyphs_->SetScaleFactor(2.5 * pointRadiusMm_);
    crossingGlyphs_->SetScaleModeToDataScalingOff();
    crossingActor_->SetVisibility(xp->GetNumberOfPoints() > 0);
  }
  lineActor_->SetVisibility(!pieces.empty());
  pointActor_->SetVisibility(!shownIndices_.empty());
  lines_->Modified();
  points_->Modified();
}

}  // namespace render
