// The surface as render::makeSurfaceActor draws it (render/surface_mapper: float points without
// VTK's shift and scale, our triangles as the index buffer) against VTK's own way, which drew
// it before: vtkPolyDataMapper given double points, 64-bit cells with every triangle and the
// same normals (so it converts with a shift and scale, the extent being over 31.6 mm, and
// builds its index buffer, leaving out triangles with coinciding corners). Both in a ray-cast
// volume with depth peeling on, as the 3D view draws segments: opaque in the CPU ray caster
// (which stops its rays at the surface's depth) and in the GPU one, translucent (peeled) in
// the GPU one. Every pixel within 1/255. Not translucent in the CPU ray caster: there VTK's
// own mapper draws a different image each frame in this offscreen window (blocks of garbage).
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>

#include "render/dvr_config.h"
#include "render/surface_actor.h"
#include "render/vtk_volume.h"
#include "tests/picking/icosphere.h"
#include "tests/render/smooth_phantom.h"

namespace {

using core::Vec3;

constexpr int kWidthPx = 240, kHeightPx = 180;

// An uneven sphere (triangles of every size and angle) through the phantom's blobs, and one
// triangle with two coinciding corners, which VTK's index buffer leaves out.
picking::TriangleMesh unevenMeshWithDegenerateTriangle() {
  picking::TriangleMesh mesh = picking_test::icosphere({2, -1, 1}, 14, 5);
  for (size_t i = 0; i < mesh.verticesLps.size(); ++i) {
    Vec3& p = mesh.verticesLps[i];
    p = Vec3{1.6 * p.x, p.y * (1 + 0.15 * std::sin(0.4 * p.x + 0.3 * p.z)), 0.8 * p.z};
  }
  const int n = static_cast<int>(mesh.verticesLps.size());
  mesh.verticesLps.push_back(mesh.verticesLps[0]);
  mesh.triangles.push_back({0, n, 1});
  return mesh;
}

// VTK's own way: double points, default (64-bit) cells, every triangle.
vtkSmartPointer<vtkPolyData> vtkWayPolyData(const picking::TriangleMesh& mesh, vtkDataArray* normals) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (const Vec3& p : mesh.verticesLps) points->InsertNextPoint(p.x, p.y, p.z);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetPointData()->SetNormals(normals);
  return poly;
}

struct Case {
  double opacity = 1;
  picking::Renderer renderer = picking::Renderer::Cpu;
};

class SurfaceUpload : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X display (scripts/test starts Xvfb)";
  }
};

TEST_P(SurfaceUpload, DrawsWhatVtksOwnMapperDraws) {
  const double opacity = GetParam().opacity;
  core::Grid grid;
  grid.dims = {56, 56, 36};
  const std::shared_ptr<io::Volume> volume = consistency::smoothVolume(grid);
  const render::VtkVolume data = render::wrapVolume(volume);
  picking::Scene scene;
  scene.volume = volume->view();
  scene.renderer = GetParam().renderer;
  scene.tf.name = "surface-upload";
  scene.tf.scalarOpacity.points = {{-1000, 0.0}, {-600, 0.0}, {0, 0.03}, {400, 0.08}, {1200, 0.3}};
  scene.tf.color = {{-1000, 0.9, 0.8, 0.7}, {3000, 1, 1, 1}};
  const auto mesh = std::make_shared<const picking::TriangleMesh>(unevenMeshWithDegenerateTriangle());
  const picking::Surface surface{mesh, opacity, {0.9, 0.45, 0.3}, "uneven"};

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(kWidthPx, kHeightPx);
  window->AddRenderer(renderer);
  renderer->SetBackground(0, 0, 0);
  render::enableTranslucentSurfacesInVolume(renderer);
  render::DvrPipeline dvr = render::makeDvr(data, scene, render::max3dTextureSize(window));
  renderer->AddVolume(dvr.volume);
  vtkCamera* c = renderer->GetActiveCamera();
  const Vec3 eye = 150.0 * core::normalized({1.0, -0.6, 0.45});
  c->SetPosition(eye.x, eye.y, eye.z);
  c->SetFocalPoint(0, 0, 0);
  c->SetViewUp(0, 0, 1);
  c->SetViewAngle(30);
  const auto draw = [&](vtkActor* actor) {
    if (actor) renderer->AddActor(actor);
    renderer->ResetCameraClippingRange();
    window->Render();
    auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
    window->GetPixelData(0, 0, kWidthPx - 1, kHeightPx - 1, 1, rgb);
    if (actor) renderer->RemoveActor(actor);
    return std::vector<unsigned char>(rgb->GetPointer(0), rgb->GetPointer(0) + 3 * kWidthPx * kHeightPx);
  };

  const render::SurfaceLook look{true, true};  // a segment's: lit, smooth
  vtkSmartPointer<vtkActor> ours = render::makeSurfaceActor(surface, look);
  vtkPolyData* prepared = render::prepareSmoothSurface(mesh);
  EXPECT_EQ(prepared->GetNumberOfPolys(), vtkIdType(mesh->triangles.size()) - 1) << "the degenerate triangle left out";
  auto vtkMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  vtkMapper->SetInputData(vtkWayPolyData(*mesh, prepared->GetPointData()->GetNormals()));
  vtkMapper->ScalarVisibilityOff();
  auto vtkWay = vtkSmartPointer<vtkActor>::New();
  vtkWay->SetMapper(vtkMapper);
  vtkWay->SetProperty(ours->GetProperty());

  const std::vector<unsigned char> volumeOnly = draw(nullptr), drawn = draw(ours), truth = draw(vtkWay);
  int covered = 0, worst = 0;
  for (size_t k = 0; k < truth.size(); ++k) {
    covered += truth[k] != volumeOnly[k];
    worst = std::max(worst, std::abs(int(drawn[k]) - int(truth[k])));
  }
  EXPECT_GT(covered, kWidthPx * kHeightPx / 10) << "the surface is drawn over a tenth of the view or more";
  EXPECT_LE(worst, 1) << "largest difference of a channel, in 1/255";
}

INSTANTIATE_TEST_SUITE_P(OpaqueAndTranslucent, SurfaceUpload,
                         ::testing::Values(Case{1.0, picking::Renderer::Cpu}, Case{1.0, picking::Renderer::Gpu},
                                           Case{0.45, picking::Renderer::Gpu}));

}  // namespace
