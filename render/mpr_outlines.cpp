#include "render/mpr_outlines.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include "render/plane_outline.h"

namespace render {

MprOutlines::MprOutlines() : lines_(vtkSmartPointer<vtkPolyData>::New()), actor_(vtkSmartPointer<vtkActor>::New()) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(lines_);
  mapper->SetScalarModeToUseCellData();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetLineWidth(2);
  actor_->GetProperty()->LightingOff();
  actor_->PickableOff();
}

void MprOutlines::setPlanes(const core::Grid& grid, const std::vector<OutlinedPlane>& planes) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  for (const OutlinedPlane& plane : planes) {
    const auto outline = planeBoxOutline(grid, plane.pointLps, plane.normalLps);
    if (outline.empty()) continue;
    std::vector<vtkIdType> ids;
    for (const core::Vec3& p : outline) ids.push_back(points->InsertNextPoint(p.x, p.y, p.z));
    ids.push_back(ids.front());  // closed
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    colours->InsertNextTypedTuple(plane.colour.data());
  }
  lines_->SetPoints(points);
  lines_->SetLines(cells);
  lines_->GetCellData()->SetScalars(colours);
  lines_->Modified();
}

void MprOutlines::setShown(bool shown) { actor_->SetVisibility(shown ? 1 : 0); }
bool MprOutlines::shown() const { return actor_->GetVisibility() != 0; }
int MprOutlines::outlineCount() const { return static_cast<int>(lines_->GetNumberOfLines()); }

}  // namespace render
