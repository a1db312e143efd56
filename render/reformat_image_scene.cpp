#include "render/reformat_image_scene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <algorithm>
#include <cmath>
#include <limits>

namespace render {

namespace {
vtkSmartPointer<vtkActor> lineActor(vtkPolyData* data, double r, double g, double b) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(1.5f);
  actor->GetProperty()->LightingOff();
  return actor;
}
// The image lies at z = 0, the lines just in front (the camera looks along +z).
constexpr double kLineZ = -0.1;
}  // namespace

ReformatImageScene::ReformatImageScene()
    : renderer_(vtkSmartPointer<vtkRenderer>::New()),
      data_(vtkSmartPointer<vtkImageData>::New()),
      actor_(vtkSmartPointer<vtkImageActor>::New()),
      lines_(vtkSmartPointer<vtkPolyData>::New()) {
  renderer_->SetBackground(0, 0, 0);
  actor_->GetProperty()->SetInterpolationTypeToLinear();
  actor_->VisibilityOff();
  renderer_->AddViewProp(actor_);
  linesActor_ = lineActor(lines_, 1.0, 0.8, 0.2);
  renderer_->AddActor(linesActor_);
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->ParallelProjectionOn();
}

ReformatImageScene::~ReformatImageScene() = default;

vtkRenderer* ReformatImageScene::renderer() const { return renderer_; }
vtkImageData* ReformatImageScene::imageData() const { return data_; }

void ReformatImageScene::attach(vtkRenderWindow* window) { window->AddRenderer(renderer_); }

void ReformatImageScene::setImage(const reformat::Image& image) {
  const bool sameGeometry = hasImage_ && image.width == image_.width && image.height == image_.height &&
                            image.pixelXMm == image_.pixelXMm && image.pixelYMm == image_.pixelYMm;
  image_ = reformat::Image{image.width, image.height, image.pixelXMm, image.pixelYMm, {}};
  data_->SetDimensions(image.width, image.height, 1);
  data_->SetSpacing(image.pixelXMm, image.pixelYMm, 1);
  data_->SetOrigin(0, 0, 0);
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetNumberOfTuples(static_cast<vtkIdType>(image.values.size()));
  // NaN (outside the volume) as the lowest finite value minus a margin: black at any level.
  float low = std::numeric_limits<float>::max();
  for (float v : image.values)
    if (std::isfinite(v)) low = std::min(low, v);
  const float outside = std::isfinite(low) && low < std::numeric_limits<float>::max() ? low - 1e4f : -1e4f;
  for (size_t i = 0; i < image.values.size(); ++i)
    values->SetValue(static_cast<vtkIdType>(i), std::isfinite(image.values[i]) ? image.values[i] : outside);
  data_->GetPointData()->SetScalars(values);
  data_->Modified();
  actor_->SetInputData(data_);
  actor_->VisibilityOn();
  hasImage_ = true;
  updateLines();
  if (!sameGeometry) fit();
}

void ReformatImageScene::clear() {
  hasImage_ = false;
  actor_->VisibilityOff();
  markerYMm_ = -1;
  updateLines();
}

void ReformatImageScene::setWindowLevel(const WindowLevel& wl) {
  actor_->GetProperty()->SetColorWindow(wl.window);
  actor_->GetProperty()->SetColorLevel(wl.level);
}

void ReformatImageScene::setMarkerRowMm(double yMm) {
  markerYMm_ = yMm;
  updateLines();
}

void ReformatImageScene::setMiddleColumnShown(bool shown) {
  middleColumn_ = shown;
  updateLines();
}

void ReformatImageScene::updateLines() {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  if (hasImage_) {
    const double w = (image_.width - 1) * image_.pixelXMm, h = (image_.height - 1) * image_.pixelYMm;
    if (markerYMm_ >= 0) {
      cells->InsertNextCell(2);
      cells->InsertCellPoint(pts->InsertNextPoint(0, markerYMm_, kLineZ));
      cells->InsertCellPoint(pts->InsertNextPoint(w, markerYMm_, kLineZ));
    }
    if (middleColumn_) {  // dashed: 4 mm on, 4 mm off, short ticks at the top and bottom only
      const double x = 0.5 * w;
      for (double y = 0; y < h; y += 8) {
        cells->InsertNextCell(2);
        cells->InsertCellPoint(pts->InsertNextPoint(x, y, kLineZ));
        cells->InsertCellPoint(pts->InsertNextPoint(x, std::min(h, y + 1.5), kLineZ));
      }
    }
  }
  lines_->Initialize();
  lines_->SetPoints(pts);
  lines_->SetLines(cells);
}

void ReformatImageScene::fit() {
  if (!hasImage_) return;
  const double w = (image_.width - 1) * image_.pixelXMm, h = (image_.height - 1) * image_.pixelYMm;
  vtkCamera* camera = renderer_->GetActiveCamera();
  // Looking along +z with view-up -y: x to the right and row 0 (y = 0) at the top.
  camera->SetFocalPoint(0.5 * w, 0.5 * h, 0);
  camera->SetPosition(0.5 * w, 0.5 * h, -1000);
  camera->SetViewUp(0, -1, 0);
  int* size = renderer_->GetSize();
  const double aspect = size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 1.0;
  camera->SetParallelScale(0.5 * std::max(h, w / std::max(aspect, 1e-6)) * 1.04);
  renderer_->ResetCameraClippingRange();
}

}  // namespace render

namespace render {

void ReformatImageScene::displayToImageMm(double xPx, double yPx, double out[3]) const {
  renderer_->SetDisplayPoint(xPx, yPx, 0);
  renderer_->DisplayToWorld();
  const double* w = renderer_->GetWorldPoint();
  const double h = w[3] != 0 ? w[3] : 1;
  for (int i = 0; i < 3; ++i) out[i] = w[i] / h;
}

}  // namespace render
