#include "render/mpr_scene.h"

#include "render/corner_texts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageReslice.h>
#include <vtkImageSliceMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

namespace render {

namespace {

using core::Vec3;

// The patient plane (other than the pane's) whose normal is along the given in-plane axis.
PatientPlane planeNormalTo(const Vec3& axisLps) {
  for (PatientPlane p : {PatientPlane::Axial, PatientPlane::Coronal, PatientPlane::Sagittal})
    if (std::abs(dot(planeAxes(p).towardsViewerLps, axisLps)) > 0.5) return p;
  return PatientPlane::Axial;
}

// 1, 2 or 5 times a power of ten, not above value.
double niceLengthBelow(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= value) return m * decade;
  return decade;
}

vtkSmartPointer<vtkMatrix4x4> matrixFromAxes(const PlaneAxes& axes, double depthMm) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  const Vec3 columns[3] = {axes.rightLps, axes.upLps, axes.towardsViewerLps};
  const Vec3 origin = depthMm * axes.towardsViewerLps;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m->SetElement(r, c, columns[c][r]);
    m->SetElement(r, 3, origin[r]);
  }
  return m;
}

// The default cross: lines along the pane's right and up, coloured as the patient planes
// they are nearest to the cut of.
std::array<CrossLine, 2> defaultCrossLines(const PlaneAxes& axes) {
  return {CrossLine{axes.rightLps, planeColour(planeNormalTo(axes.upLps))},
          CrossLine{axes.upLps, planeColour(planeNormalTo(axes.rightLps))}};
}

constexpr double kHandleHalfSizePx = 5;

// An overlay actor for `data`, coloured by its cell scalars, unlit, hidden until shown.
vtkSmartPointer<vtkActor> hiddenCellColouredActor(vtkPolyData* data) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->SetScalarModeToUseCellData();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->VisibilityOff();
  return actor;
}

}  // namespace

MprScene::MprScene(PatientPlane plane) : MprScene(planeName(plane), planeColour(plane), planeAxes(plane)) {}

MprScene::MprScene(const std::string& name, const Rgb& colour, const PlaneAxes& axes)
    : name_(name),
      colour_(colour),
      axes_(axes),
      crossLineSpecs_(defaultCrossLines(axes)),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      overlay_(vtkSmartPointer<vtkRenderer>::New()),
      reslice_(vtkSmartPointer<vtkImageReslice>::New()),
      lpsToImage_(vtkSmartPointer<vtkMatrix4x4>::New()),
      sliceToLps_(matrixFromAxes(axes_, 0)),
      resliceAxes_(vtkSmartPointer<vtkMatrix4x4>::New()),
      imageActor_(vtkSmartPointer<vtkImageActor>::New()) {
  renderer_->SetBackground(0, 0, 0);
  overlay_->SetLayer(1);
  overlay_->InteractiveOff();
  overlay_->SetActiveCamera(renderer_->GetActiveCamera());
  renderer_->GetActiveCamera()->ParallelProjectionOn();

  reslice_->SetInterpolationModeToLinear();
  reslice_->SetOutputDimensionality(2);
  reslice_->SetResliceAxes(resliceAxes_);
  imageActor_->GetMapper()->SetInputConnection(reslice_->GetOutputPort());
  imageActor_->GetProperty()->SetInterpolationTypeToLinear();
  imageActor_->SetUserMatrix(sliceToLps_);
  imageActor_->VisibilityOff();
  renderer_->AddViewProp(imageActor_);
  startObserver_ = renderer_->AddObserver(vtkCommand::StartEvent, this, &MprScene::updateForViewport);
  buildOverlays();
}

// The render window may outlive the scene by a moment (Qt deletes the widget after us).
MprScene::~MprScene() { renderer_->RemoveObserver(startObserver_); }

void MprScene::buildOverlays() {
  // Crosshair: two lines through the crosshair, in the world (LPS) so they follow zoom/pan.
  crossPoints_ = vtkSmartPointer<vtkPoints>::New();
  // Four segments (left, right, below, above) leave a gap at the centre, as in Slicer, so
  // the voxel under the crosshair stays visible.
  crossPoints_->SetNumberOfPoints(8);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  for (vtkIdType segment = 0; segment < 4; ++segment) {
    const vtkIdType ends[2] = {2 * segment, 2 * segment + 1};
    lines->InsertNextCell(2, ends);
    colours->InsertNextTypedTuple(crossLineSpecs_[segment < 2 ? 0 : 1].colour.data());
  }
  crossLines_ = vtkSmartPointer<vtkPolyData>::New();
  crossLines_->SetPoints(crossPoints_);
  crossLines_->SetLines(lines);
  crossLines_->GetCellData()->SetScalars(colours);
  crossActor_ = hiddenCellColouredActor(crossLines_);
  crossActor_->GetProperty()->SetLineWidth(1.5f);
  overlay_->AddViewProp(crossActor_);

  // Rotation handles: a small filled square on each side of each line (Slicer, OHIF).
  handlePoints_ = vtkSmartPointer<vtkPoints>::New();
  handlePoints_->SetNumberOfPoints(16);
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  auto handleColours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  handleColours->SetNumberOfComponents(3);
  for (vtkIdType h = 0; h < 4; ++h) {
    const vtkIdType corners[4] = {4 * h, 4 * h + 1, 4 * h + 2, 4 * h + 3};
    quads->InsertNextCell(4, corners);
    handleColours->InsertNextTypedTuple(crossLineSpecs_[h < 2 ? 0 : 1].colour.data());
  }
  handles_ = vtkSmartPointer<vtkPolyData>::New();
  handles_->SetPoints(handlePoints_);
  handles_->SetPolys(quads);
  handles_->GetCellData()->SetScalars(handleColours);
  handleActor_ = hiddenCellColouredActor(handles_);
  overlay_->AddViewProp(handleActor_);

  // Orientation letters at the middle of the left, right, top and bottom edges.
  const double positions[4][2] = {{0.01, 0.5}, {0.99, 0.5}, {0.5, 0.99}, {0.5, 0.01}};
  for (size_t e = 0; e < 4; ++e) {
    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    text->SetPosition(positions[e][0], positions[e][1]);
    vtkTextProperty* p = text->GetTextProperty();
    p->SetJustification(e == 0 ? VTK_TEXT_LEFT : (e == 1 ? VTK_TEXT_RIGHT : VTK_TEXT_CENTERED));
    p->SetVerticalJustification(e == 2 ? VTK_TEXT_TOP : (e == 3 ? VTK_TEXT_BOTTOM : VTK_TEXT_CENTERED));
    p->SetColor(1.0, 0.85, 0.55);
    p->BoldOn();
    // A dark box keeps a letter readable where a crosshair line runs through it.
    p->SetBackgroundColor(0, 0, 0);
    p->SetBackgroundOpacity(0.6);
    text->VisibilityOff();
    overlay_->AddViewProp(text);
    letters_[e] = text;
  }
  updateLetters();

  // Corner texts: plane name (top left), W/L (top right), slice (bottom left). Plain text
  // actors: vtkCornerAnnotation refits its font on every text change, which costs more
  // than the whole slice frame.
  const auto colour = colour_;
  const double corners[3][2] = {{0.01, 0.99}, {0.99, 0.99}, {0.01, 0.01}};
  for (size_t c = 0; c < 3; ++c) {
    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    text->SetPosition(corners[c][0], corners[c][1]);
    vtkTextProperty* p = text->GetTextProperty();
    p->SetJustification(c == 1 ? VTK_TEXT_RIGHT : VTK_TEXT_LEFT);
    p->SetVerticalJustification(c == 2 ? VTK_TEXT_BOTTOM : VTK_TEXT_TOP);
    p->SetColor(colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0);
    p->ShadowOn();
    overlay_->AddViewProp(text);
    cornerTexts_[c] = text;
  }
  cornerTexts_[0]->SetInput(name_.c_str());

  // Scale bar: a horizontal bar with end ticks at the bottom right, in viewport pixels.
  scalePoints_ = vtkSmartPointer<vtkPoints>::New();
  scalePoints_->SetNumberOfPoints(6);
  auto scaleCells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType bar[2] = {0, 1}, leftTick[2] = {2, 3}, rightTick[2] = {4, 5};
  scaleCells->InsertNextCell(2, bar);
  scaleCells->InsertNextCell(2, leftTick);
  scaleCells->InsertNextCell(2, rightTick);
  scaleLines_ = vtkSmartPointer<vtkPolyData>::New();
  scaleLines_->SetPoints(scalePoints_);
  scaleLines_->SetLines(scaleCells);
  auto scaleMapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  scaleMapper->SetInputData(scaleLines_);
  scaleActor_ = vtkSmartPointer<vtkActor2D>::New();
  scaleActor_->SetMapper(scaleMapper);
  scaleActor_->GetProperty()->SetColor(0.9, 0.9, 0.9);
  scaleActor_->GetProperty()->SetLineWidth(2);
  scaleActor_->VisibilityOff();
  overlay_->AddViewProp(scaleActor_);
  scaleLabel_ = vtkSmartPointer<vtkTextActor>::New();
  scaleLabel_->GetTextProperty()->SetJustification(VTK_TEXT_CENTERED);
  scaleLabel_->GetTextProperty()->SetVerticalJustification(VTK_TEXT_BOTTOM);
  scaleLabel_->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
  scaleLabel_->GetTextProperty()->ShadowOn();
  scaleLabel_->VisibilityOff();
  overlay_->AddViewProp(scaleLabel_);
}

void MprScene::attach(vtkRenderWindow* window) {
  window->SetNumberOfLayers(2);
  window->AddRenderer(renderer_);
  window->AddRenderer(overlay_);
}

void MprScene::setVolume(vtkImageData* image, vtkMatrix4x4* modelToLps, const core::Grid& grid,
                         double backgroundValue, const picking::Rescale& rescale) {
  rescale_ = rescale;
  vtkMatrix4x4::Invert(modelToLps, lpsToImage_);
  reslice_->SetInputData(image);
  reslice_->SetBackgroundLevel(backgroundValue);

  grid_ = grid;
  smallestSpacingMm_ = std::min({grid.spacingMm.x, grid.spacingMm.y, grid.spacingMm.z});
  negativeSlope_ = rescale.slope < 0;
  const auto corners = grid.cornersLps();
  diagonalMm_ = std::max(1.0, norm(corners[7] - corners[0]) + norm(corners[6] - corners[1]));
  updateExtent();
  configureSlab(reslice_, slab_, smallestSpacingMm_, negativeSlope_);
  hasVolume_ = true;
  imageActor_->VisibilityOn();
  crossActor_->VisibilityOn();
  handleActor_->SetVisibility(handlesShown_);
  for (auto& letter : letters_) letter->VisibilityOn();
  scaleActor_->VisibilityOn();
  scaleLabel_->VisibilityOn();
  resetView();
}

void MprScene::clearVolume() {
  hasVolume_ = false;
  reslice_->SetInputData(nullptr);
  imageActor_->VisibilityOff();
  crossActor_->VisibilityOff();
  handleActor_->VisibilityOff();
  for (auto& letter : letters_) letter->VisibilityOff();
  scaleActor_->VisibilityOff();
  scaleLabel_->VisibilityOff();
  setTexts("", "");
}

void MprScene::setCrosshair(const Vec3& crosshairLps) {
  crosshairLps_ = crosshairLps;
  depthMm_ = dot(crosshairLps, axes_.towardsViewerLps);
  sliceToLps_->DeepCopy(matrixFromAxes(axes_, depthMm_));
  // Output (plane) coordinates -> LPS -> image coordinates; the image's own matrix may be sheared.
  vtkMatrix4x4::Multiply4x4(lpsToImage_, sliceToLps_, resliceAxes_);
  resliceAxes_->Modified();
  imageActor_->SetUserMatrix(sliceToLps_);
}

void MprScene::updateExtent() {
  // The output covers the volume's projection on the plane, so scrolling keeps the extent.
  extentMm_ = {1e300, -1e300, 1e300, -1e300};
  for (const Vec3& c : grid_.cornersLps()) {
    const double u = dot(c, axes_.rightLps), v = dot(c, axes_.upLps);
    extentMm_[0] = std::min(extentMm_[0], u);
    extentMm_[1] = std::max(extentMm_[1], u);
    extentMm_[2] = std::min(extentMm_[2], v);
    extentMm_[3] = std::max(extentMm_[3], v);
  }
  const double widthMm = extentMm_[1] - extentMm_[0], heightMm = extentMm_[3] - extentMm_[2];
  // Pixels as fine as the finest voxel spacing, at most 1024 a side (keeps 512^3 scrolling light).
  const double pixelMm = (draft_ ? 2 : 1) * std::max(smallestSpacingMm_, std::max(widthMm, heightMm) / 1023.0);
  const int nx = static_cast<int>(std::floor(widthMm / pixelMm)) + 1;
  const int ny = static_cast<int>(std::floor(heightMm / pixelMm)) + 1;
  const double* spacing = reslice_->GetOutputSpacing();
  reslice_->SetOutputSpacing(pixelMm, pixelMm, spacing[2]);
  reslice_->SetOutputOrigin(extentMm_[0], extentMm_[2], 0);
  reslice_->SetOutputExtent(0, nx - 1, 0, ny - 1, 0, 0);
}

void MprScene::updateLetters() {
  const Vec3 edges[4] = {-1.0 * axes_.rightLps, axes_.rightLps, axes_.upLps, -1.0 * axes_.upLps};
  for (size_t e = 0; e < 4; ++e) letters_[e]->SetInput(orientationLetters(edges[e]).c_str());
}

void MprScene::setAxes(const PlaneAxes& axes) {
  axes_ = axes;
  if (hasVolume_) updateExtent();
  updateLetters();
  setCrossLines(defaultCrossLines(axes_));
  setCrosshair(crosshairLps_);
}

void MprScene::setCrossLines(const std::array<CrossLine, 2>& lines) {
  crossLineSpecs_ = lines;
  auto* colours = vtkUnsignedCharArray::SafeDownCast(crossLines_->GetCellData()->GetScalars());
  auto* handleColours = vtkUnsignedCharArray::SafeDownCast(handles_->GetCellData()->GetScalars());
  for (vtkIdType i = 0; i < 4; ++i) {
    colours->SetTypedTuple(i, lines[i < 2 ? 0 : 1].colour.data());
    handleColours->SetTypedTuple(i, lines[i < 2 ? 0 : 1].colour.data());
  }
  colours->Modified();
  handleColours->Modified();
}

void MprScene::setRotationHandlesShown(bool shown) {
  handlesShown_ = shown;
  handleActor_->SetVisibility(shown && hasVolume_);
}

void MprScene::setDraft(bool draft) {
  if (draft == draft_) return;
  draft_ = draft;
  if (hasVolume_) updateExtent();
}

void MprScene::setSlab(const Slab& slab) {
  slab_ = slab;
  configureSlab(reslice_, slab_, smallestSpacingMm_, negativeSlope_);
}

double MprScene::depthExtentMm() const {
  double low = 1e300, high = -1e300;
  for (const Vec3& c : grid_.cornersLps()) {
    low = std::min(low, dot(c, axes_.towardsViewerLps));
    high = std::max(high, dot(c, axes_.towardsViewerLps));
  }
  return hasVolume_ ? high - low : 0;
}

void MprScene::updateHandles(double mmPerLogicalPx) {
  const Vec3 onPlane = crosshairLps_ + (depthMm_ - dot(crosshairLps_, axes_.towardsViewerLps)) * axes_.towardsViewerLps;
  const double offset = kRotationHandleOffsetPx * mmPerLogicalPx, half = kHandleHalfSizePx * mmPerLogicalPx;
  for (int h = 0; h < 4; ++h) {
    const Vec3& d = crossLineSpecs_[h < 2 ? 0 : 1].directionLps;
    const Vec3 c = onPlane + ((h % 2 == 0 ? 1.0 : -1.0) * offset) * d;
    const Vec3 a = half * axes_.rightLps, b = half * axes_.upLps;
    const Vec3 corners[4] = {c - a - b, c + a - b, c + a + b, c - a + b};
    for (int k = 0; k < 4; ++k) handlePoints_->SetPoint(4 * h + k, corners[k].x, corners[k].y, corners[k].z);
  }
  handlePoints_->Modified();
}

void MprScene::updateCrossLines(double gapMm) {
  const double reach = 10 * diagonalMm_;  // lines span any zoom and pan
  // The crosshair on this pane's plane (it lies there unless the slab moved the plane).
  const Vec3 onPlane = crosshairLps_ + (depthMm_ - dot(crosshairLps_, axes_.towardsViewerLps)) * axes_.towardsViewerLps;
  const Vec3& a = crossLineSpecs_[0].directionLps;
  const Vec3& b = crossLineSpecs_[1].directionLps;
  const Vec3 ends[8] = {onPlane - reach * a, onPlane - gapMm * a, onPlane + gapMm * a, onPlane + reach * a,
                        onPlane - reach * b, onPlane - gapMm * b, onPlane + gapMm * b, onPlane + reach * b};
  for (int i = 0; i < 8; ++i) crossPoints_->SetPoint(i, ends[i].x, ends[i].y, ends[i].z);
  crossPoints_->Modified();
}

void MprScene::setWindowLevel(const WindowLevel& windowLevel) {
  const WindowLevel voxels = inVoxelUnits(windowLevel, rescale_);
  imageActor_->GetProperty()->SetColorWindow(voxels.window);
  imageActor_->GetProperty()->SetColorLevel(voxels.level);
}

void MprScene::setTexts(const std::string& sliceText, const std::string& windowLevelText) {
  windowLevelText_ = windowLevelText;
  sliceText_ = sliceText;
  updateCornerTexts();
}

void MprScene::setAnnotations(const std::string& patientText, const std::string& studyText) {
  patientText_ = patientText;
  studyText_ = studyText;
  updateCornerTexts();
}

void MprScene::updateCornerTexts() {
  // Side by side at the top, the two blocks must not run into each other: a pane too narrow
  // for both keeps the patient's name, its plane and its W/L.
  const int* size = renderer_->GetSize();
  const size_t left = std::max(longestLine(patientText_), name_.size());
  const size_t right = std::max(longestLine(studyText_), windowLevelText_.size());
  compactTexts_ = cornerTextsCollide(left, right, 13 * devicePixelRatio_, size[0]);
  const std::string patient = compactTexts_ ? firstLine(patientText_) : patientText_;
  const std::string study = compactTexts_ ? std::string() : studyText_;
  const std::string topLeft = patient.empty() ? name_ : patient + "\n" + name_;
  const std::string topRight = study.empty() ? windowLevelText_ : study + "\n" + windowLevelText_;
  cornerTexts_[0]->SetInput(topLeft.c_str());
  cornerTexts_[1]->SetInput(topRight.c_str());
  cornerTexts_[2]->SetInput(sliceText_.c_str());
}

void MprScene::resetView() {
  zoom_ = 1;
  panRightMm_ = panUpMm_ = 0;
}

void MprScene::zoomBy(double factor) { zoom_ = std::clamp(zoom_ * factor, 0.05, 100.0); }

void MprScene::panByPixels(double dxDevicePx, double dyDevicePxDown) {
  const int* size = renderer_->GetSize();
  if (size[1] <= 0) return;
  const double mmPerPx = 2 * renderer_->GetActiveCamera()->GetParallelScale() / size[1];
  // The image follows the mouse: the camera moves the other way.
  panRightMm_ -= dxDevicePx * mmPerPx;
  panUpMm_ += dyDevicePxDown * mmPerPx;
}

void MprScene::updateForViewport() {
  const double devicePixelRatio = devicePixelRatio_;
  const int* size = renderer_->GetSize();
  const int width = size[0], height = size[1];
  if (!hasVolume_ || width <= 0 || height <= 0) return;
  const double widthMm = extentMm_[1] - extentMm_[0], heightMm = extentMm_[3] - extentMm_[2];
  const double fitScale = 0.5 * std::max(heightMm, widthMm * height / width) * 1.05 + 1e-6;
  vtkCamera* camera = renderer_->GetActiveCamera();
  const Vec3 focal = depthMm_ * axes_.towardsViewerLps +
                     (0.5 * (extentMm_[0] + extentMm_[1]) + panRightMm_) * axes_.rightLps +
                     (0.5 * (extentMm_[2] + extentMm_[3]) + panUpMm_) * axes_.upLps;
  const double distance = 2 * diagonalMm_;
  const Vec3 position = focal + distance * axes_.towardsViewerLps;
  camera->SetFocalPoint(focal.x, focal.y, focal.z);
  camera->SetPosition(position.x, position.y, position.z);
  camera->SetViewUp(axes_.upLps.x, axes_.upLps.y, axes_.upLps.z);
  camera->SetParallelScale(fitScale / zoom_);
  camera->SetClippingRange(0.5 * distance, 1.5 * distance);
  const double mmPerLogicalPx = devicePixelRatio * 2 * camera->GetParallelScale() / height;
  updateCrossLines(8 * mmPerLogicalPx);
  updateHandles(mmPerLogicalPx);

  const int fontPx = static_cast<int>(std::lround(16 * devicePixelRatio));
  for (auto& letter : letters_) letter->GetTextProperty()->SetFontSize(fontPx);
  scaleLabel_->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(13 * devicePixelRatio)));
  // A fixed size: the corner texts must not grow into the orientation letters.
  for (auto& text : cornerTexts_) text->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(13 * devicePixelRatio)));
  updateCornerTexts();  // the pane's width decides how much of them fits
  updateScaleBar(width, height, devicePixelRatio);
}

void MprScene::updateScaleBar(int widthPx, int heightPx, double devicePixelRatio) {
  const double mmPerPx = 2 * renderer_->GetActiveCamera()->GetParallelScale() / heightPx;
  const double lengthMm = niceLengthBelow(0.2 * widthPx * mmPerPx);
  const double lengthPx = lengthMm / mmPerPx;
  const double right = widthPx - 12 * devicePixelRatio, bottom = 40 * devicePixelRatio;
  const double tick = 5 * devicePixelRatio;
  const double points[6][2] = {{right - lengthPx, bottom}, {right, bottom},
                               {right - lengthPx, bottom}, {right - lengthPx, bottom + tick},
                               {right, bottom},            {right, bottom + tick}};
  for (int i = 0; i < 6; ++i) scalePoints_->SetPoint(i, points[i][0], points[i][1], 0);
  scalePoints_->Modified();
  char label[32];
  std::snprintf(label, sizeof label, lengthMm >= 10 ? "%.0f mm" : "%g mm", lengthMm);
  scaleLabel_->SetInput(label);
  scaleLabel_->SetPosition(right - 0.5 * lengthPx, bottom + tick + 2 * devicePixelRatio);
}

Vec3 MprScene::displayToLps(double xDevicePx, double yDevicePxUp) const {
  renderer_->SetDisplayPoint(xDevicePx, yDevicePxUp, 0);
  renderer_->DisplayToWorld();
  const double* world = renderer_->GetWorldPoint();
  const double w = world[3] != 0 ? world[3] : 1;
  const Vec3 p{world[0] / w, world[1] / w, world[2] / w};
  // Parallel projection: slide along the view direction onto the slice plane.
  return p + (depthMm_ - dot(p, axes_.towardsViewerLps)) * axes_.towardsViewerLps;
}

vtkImageData* MprScene::sliceImage() const {
  if (!hasVolume_) return nullptr;
  reslice_->Update();
  return reslice_->GetOutput();
}

std::array<std::string, 4> MprScene::orientationLabels() const {
  std::array<std::string, 4> labels;
  for (size_t e = 0; e < 4; ++e) labels[e] = letters_[e]->GetInput() ? letters_[e]->GetInput() : "";
  return labels;
}

}  // namespace render
