#include "render/surface_actor.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyDataNormals.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>

namespace render {

vtkSmartPointer<vtkPolyData> surfacePolyData(const picking::TriangleMesh& mesh) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.verticesLps.size()));
  for (std::size_t i = 0; i < mesh.verticesLps.size(); ++i) {
    const core::Vec3& p = mesh.verticesLps[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()), static_cast<vtkIdType>(3 * mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

vtkSmartPointer<vtkActor> makeSurfaceActor(const picking::Surface& surface, const SurfaceLook& look) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  if (surface.mesh && look.smooth) {
    auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
    normals->SetInputData(surfacePolyData(*surface.mesh));
    normals->SplittingOff();
    normals->ConsistencyOff();  // keep the mesh's own orientation
    mapper->SetInputConnection(normals->GetOutputPort());
  } else if (surface.mesh) {
    mapper->SetInputData(surfacePolyData(*surface.mesh));
  }
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(surface.colour[0], surface.colour[1], surface.colour[2]);
  p->SetOpacity(surface.opacity);
  p->BackfaceCullingOff();
  p->FrontfaceCullingOff();
  if (look.smooth) p->SetSpecular(0.2);
  if (!look.lit) {
    p->SetAmbient(1.0);
    p->SetDiffuse(0.0);
    p->SetSpecular(0.0);
    p->LightingOff();
  }
  return actor;
}

void enableTranslucentSurfacesInVolume(vtkRenderer* renderer, int maxPeels) {
  renderer->SetUseDepthPeeling(1);
  renderer->SetUseDepthPeelingForVolumes(true);
  renderer->SetMaximumNumberOfPeels(maxPeels);
  renderer->SetOcclusionRatio(0.0);  // peel until done (or maxPeels), no early stop
  if (vtkRenderWindow* w = renderer->GetRenderWindow()) {
    w->SetAlphaBitPlanes(1);
    // Peeling needs a single-sample framebuffer: in a multisampled one (the Qt widget's 4
    // samples) VTK 9.1 drew neither the volume nor the surfaces, only the background.
    w->SetMultiSamples(0);
  }
}

}  // namespace render
