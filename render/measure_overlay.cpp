#include "render/measure_overlay.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "render/overlay_layer.h"

namespace render {
namespace {

// Measurement yellow (as Slicer's rulers), the selected one in cyan, the grabbed point magenta
// (no pane colour, and unlike white it shows on bone).
constexpr double kColour[3] = {1.0, 0.85, 0.2};
constexpr double kSelectedColour[3] = {0.3, 0.95, 1.0};
constexpr double kGrabbedColour[3] = {1.0, 0.3, 1.0};

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data, const double colour[3]) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

void clear(vtkPolyData* data) {
  data->SetPoints(vtkSmartPointer<vtkPoints>::New());
  data->SetLines(vtkSmartPointer<vtkCellArray>::New());
  data->SetVerts(vtkSmartPointer<vtkCellArray>::New());
}

vtkIdType add(vtkPolyData* data, const core::Vec3& p) { return data->GetPoints()->InsertNextPoint(p.x, p.y, p.z); }

}  // namespace

MeasureOverlay::MeasureOverlay(vtkRenderer* pane)
    : renderer_(vtkSmartPointer<vtkRenderer>::New()),
      lines_(vtkSmartPointer<vtkPolyData>::New()),
      selectedLines_(vtkSmartPointer<vtkPolyData>::New()),
      points_(vtkSmartPointer<vtkPolyData>::New()),
      grabbed_(vtkSmartPointer<vtkPolyData>::New()) {
  for (vtkPolyData* d : {lines_.Get(), selectedLines_.Get(), points_.Get(), grabbed_.Get()}) clear(d);
  lineActor_ = actorFor(lines_, kColour);
  lineActor_->GetProperty()->SetLineWidth(2);
  selectedActor_ = actorFor(selectedLines_, kSelectedColour);
  selectedActor_->GetProperty()->SetLineWidth(3);
  pointActor_ = actorFor(points_, kColour);
  pointActor_->GetProperty()->SetPointSize(9);
  pointActor_->GetProperty()->RenderPointsAsSpheresOn();
  grabbedActor_ = actorFor(grabbed_, kGrabbedColour);
  grabbedActor_->GetProperty()->SetPointSize(15);
  grabbedActor_->GetProperty()->RenderPointsAsSpheresOn();
  for (vtkActor* a : {lineActor_.Get(), selectedActor_.Get(), pointActor_.Get(), grabbedActor_.Get()})
    renderer_->AddActor(a);

  render::stackOverPane(renderer_, pane);
}

MeasureOverlay::~MeasureOverlay() {
  render::unstackFromPane(renderer_);
}

void MeasureOverlay::show(const std::vector<MeasureGeometry>& measures) {
  for (vtkPolyData* d : {lines_.Get(), selectedLines_.Get(), points_.Get(), grabbed_.Get()}) clear(d);
  for (const vtkSmartPointer<vtkTextActor>& label : labels_) renderer_->RemoveActor2D(label);
  labels_.clear();
  for (const MeasureGeometry& m : measures) {
    vtkPolyData* lines = m.selected ? selectedLines_.Get() : lines_.Get();
    for (const auto& s : m.segments) {
      const vtkIdType ids[2] = {add(lines, s[0]), add(lines, s[1])};
      lines->GetLines()->InsertNextCell(2, ids);
    }
    for (const core::Vec3& p : m.points) {
      const vtkIdType id = add(points_, p);
      points_->GetVerts()->InsertNextCell(1, &id);
    }
    if (m.grabbed) {
      const vtkIdType id = add(grabbed_, *m.grabbed);
      grabbed_->GetVerts()->InsertNextCell(1, &id);
    }
    if (!m.labelAt || m.label.empty()) continue;
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(m.label.c_str());
    label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    label->GetPositionCoordinate()->SetValue(m.labelAt->x, m.labelAt->y, m.labelAt->z);
    vtkTextProperty* text = label->GetTextProperty();
    text->SetFontSize(15);
    text->BoldOn();
    text->ShadowOn();
    const double* c = m.selected ? kSelectedColour : kColour;
    text->SetColor(c[0], c[1], c[2]);
    text->SetVerticalJustificationToBottom();
    label->PickableOff();
    renderer_->AddActor2D(label);
    labels_.push_back(label);
  }
  for (vtkPolyData* d : {lines_.Get(), selectedLines_.Get(), points_.Get(), grabbed_.Get()}) d->Modified();
}

vtkRenderer* MeasureOverlay::renderer() const { return renderer_; }

}  // namespace render
