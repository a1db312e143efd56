#include "render/surface_actor.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkTypeInt32Array.h>

#include <array>
#include <cmath>
#include <vector>

#include "picking/mesh_keyed_cache.h"
#include "render/surface_mapper.h"

namespace render {
namespace {

void addVertexNormals(vtkPolyData& poly, const picking::TriangleMesh& mesh) {
  std::vector<double> sum(3 * mesh.verticesLps.size(), 0.0);
  for (const auto& t : mesh.triangles) {
    const core::Vec3 &a = mesh.verticesLps[size_t(t[0])], &b = mesh.verticesLps[size_t(t[1])],
                     &c = mesh.verticesLps[size_t(t[2])];
    const core::Vec3 n = core::cross(b - a, c - a);
    const double length = core::norm(n);
    if (!(length > 0)) continue;  // a degenerate triangle adds nothing, as in vtkPolyDataNormals
    for (int v : t)
      for (int k = 0; k < 3; ++k) sum[3 * size_t(v) + size_t(k)] += n[k] / length;
  }
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.verticesLps.size()));
  for (size_t i = 0; i < mesh.verticesLps.size(); ++i) {
    const double* s = &sum[3 * i];
    const double length = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    const double f = length > 0 ? 1 / length : 0;
    normals->SetTypedTuple(static_cast<vtkIdType>(i), std::array<float, 3>{float(s[0] * f), float(s[1] * f), float(s[2] * f)}.data());
  }
  poly.GetPointData()->SetNormals(normals);
}

using SmoothSurfaceCache = picking::MeshKeyedCache<vtkSmartPointer<vtkPolyData>>;

SmoothSurfaceCache& smoothCache() {
  static SmoothSurfaceCache cache;
  return cache;
}

}  // namespace

vtkSmartPointer<vtkPolyData> prepareSmoothSurface(const std::shared_ptr<const picking::TriangleMesh>& mesh) {
  if (auto kept = smoothCache().find(mesh)) return kept;
  auto poly = surfacePolyData(*mesh, true);  // outside the lock: it may take a while
  smoothCache().keep(mesh, poly);
  return poly;
}

vtkSmartPointer<vtkPolyData> surfacePolyData(const picking::TriangleMesh& mesh, bool normals) {
  // Float points and 32-bit triangles: the buffers SurfaceMapper uploads as they are.
  auto coordinates = vtkSmartPointer<vtkFloatArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(mesh.verticesLps.size()));
  float* xyz = coordinates->GetPointer(0);
  for (const core::Vec3& p : mesh.verticesLps) {
    *xyz++ = float(p.x);
    *xyz++ = float(p.y);
    *xyz++ = float(p.z);
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  // A triangle whose corners coincide (in float) is left out, as VTK's index buffer leaves it:
  // it was never drawn.
  const float* f = coordinates->GetPointer(0);
  const auto same = [f](int a, int b) {
    return f[3 * a] == f[3 * b] && f[3 * a + 1] == f[3 * b + 1] && f[3 * a + 2] == f[3 * b + 2];
  };
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(3 * mesh.triangles.size()));
  vtkTypeInt32* ids = connectivity->GetPointer(0);
  for (const auto& t : mesh.triangles) {
    if (same(t[0], t[1]) || same(t[1], t[2]) || same(t[0], t[2])) continue;
    for (int v : t) *ids++ = v;
  }
  const vtkIdType kept = static_cast<vtkIdType>(ids - connectivity->GetPointer(0)) / 3;
  if (3 * kept != connectivity->GetNumberOfValues()) connectivity->Resize(3 * kept);
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(kept + 1);
  for (vtkIdType i = 0; i <= kept; ++i) offsets->SetValue(i, static_cast<vtkTypeInt32>(3 * i));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  if (normals) addVertexNormals(*poly, mesh);
  double bounds[6];
  poly->GetCellsBounds(bounds);  // kept with the data: the first frame asks the mapper for them
  return poly;
}

vtkSmartPointer<vtkActor> makeSurfaceActor(const picking::Surface& surface, const SurfaceLook& look) {
  auto mapper = vtkSmartPointer<SurfaceMapper>::New();
  if (surface.mesh && look.smooth) {
    mapper->SetInputData(prepareSmoothSurface(surface.mesh));  // the mesh's own orientation kept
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
