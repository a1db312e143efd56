#include "render/crop_box_overlay.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "render/overlay_layer.h"

namespace render {

CropBoxOverlay::CropBoxOverlay(vtkRenderer* pane)
    : renderer_(vtkSmartPointer<vtkRenderer>::New()), data_(vtkSmartPointer<vtkPolyData>::New()) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data_);
  lines_ = vtkSmartPointer<vtkActor>::New();
  lines_->SetMapper(mapper);
  lines_->GetProperty()->SetRepresentationToWireframe();
  lines_->GetProperty()->SetLineWidth(2);
  // The same polydata's points drawn as squares: the corners to grab.
  corners_ = vtkSmartPointer<vtkActor>::New();
  corners_->SetMapper(mapper);
  corners_->GetProperty()->SetRepresentationToPoints();
  corners_->GetProperty()->SetPointSize(8);
  for (vtkActor* a : {lines_.Get(), corners_.Get()}) {
    a->GetProperty()->SetColor(kCropColour[0], kCropColour[1], kCropColour[2]);
    a->GetProperty()->LightingOff();
    a->PickableOff();
    a->VisibilityOff();
    renderer_->AddActor(a);
  }
  render::stackOverPane(renderer_, pane);
}

CropBoxOverlay::~CropBoxOverlay() {
  render::unstackFromPane(renderer_);
}

void CropBoxOverlay::show(const CropBoxCut& cut) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto polygon = vtkSmartPointer<vtkCellArray>::New();
  if (!cut.cornersLps.empty()) {
    polygon->InsertNextCell(vtkIdType(cut.cornersLps.size()));
    for (const core::Vec3& p : cut.cornersLps) polygon->InsertCellPoint(points->InsertNextPoint(p.x, p.y, p.z));
  }
  data_->SetPoints(points);
  data_->SetPolys(polygon);
  data_->Modified();
  const int visible = cut.cornersLps.empty() ? 0 : 1;
  lines_->SetVisibility(visible);
  corners_->SetVisibility(visible);
}

bool CropBoxOverlay::shown() const { return lines_->GetVisibility() != 0; }

}  // namespace render
