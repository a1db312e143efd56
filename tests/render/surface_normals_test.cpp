// The smooth surface's vertex normals (render/surface_actor: computed with the polydata, off the
// GUI thread where a worker makes the mesh) against VTK's own vtkPolyDataNormals without
// splitting or consistency, which drew segment surfaces before; and the prepared polydata kept
// while its mesh lives.
#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyDataNormals.h>

#include <cmath>
#include <memory>

#include "render/surface_actor.h"
#include "tests/picking/icosphere.h"

namespace {

using picking_test::icosphere;

// An icosphere stretched and dented so that the triangles at a vertex differ in size and angle.
picking::TriangleMesh unevenMesh() {
  picking::TriangleMesh mesh = icosphere({3, -2, 5}, 10, 3);
  for (size_t i = 0; i < mesh.verticesLps.size(); ++i) {
    core::Vec3& p = mesh.verticesLps[i];
    p = core::Vec3{3 + 1.7 * (p.x - 3), -2 + (p.y + 2) * (1 + 0.2 * std::sin(0.7 * double(i))), 5 + 0.6 * (p.z - 5)};
  }
  return mesh;
}

TEST(SurfaceNormals, EqualVtkPolyDataNormalsWithoutSplittingOrConsistency) {
  const auto mesh = std::make_shared<const picking::TriangleMesh>(unevenMesh());
  auto vtkNormals = vtkSmartPointer<vtkPolyDataNormals>::New();
  vtkNormals->SetInputData(render::surfacePolyData(*mesh));
  vtkNormals->SplittingOff();
  vtkNormals->ConsistencyOff();
  vtkNormals->Update();
  vtkDataArray* truth = vtkNormals->GetOutput()->GetPointData()->GetNormals();
  const vtkSmartPointer<vtkPolyData> prepared = render::prepareSmoothSurface(mesh);
  vtkDataArray* ours = prepared->GetPointData()->GetNormals();
  ASSERT_NE(truth, nullptr);
  ASSERT_NE(ours, nullptr);
  ASSERT_EQ(ours->GetNumberOfTuples(), truth->GetNumberOfTuples());
  ASSERT_EQ(prepared->GetNumberOfPoints(), vtkNormals->GetOutput()->GetNumberOfPoints());
  double worst = 0;
  for (vtkIdType i = 0; i < ours->GetNumberOfTuples(); ++i)
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(ours->GetComponent(i, k) - truth->GetComponent(i, k)));
  EXPECT_LT(worst, 1e-5) << "largest difference of a normal's component";
  EXPECT_EQ(prepared->GetNumberOfPolys(), vtkIdType(mesh->triangles.size()));
}

TEST(SurfaceNormals, PreparedPolyDataIsKeptWhileTheMeshLives) {
  auto mesh = std::make_shared<const picking::TriangleMesh>(icosphere({0, 0, 0}, 5, 2));
  vtkPolyData* first = render::prepareSmoothSurface(mesh).Get();
  EXPECT_EQ(render::prepareSmoothSurface(mesh).Get(), first) << "built once";
  const auto other = std::make_shared<const picking::TriangleMesh>(icosphere({0, 0, 0}, 5, 1));
  EXPECT_NE(render::prepareSmoothSurface(other).Get(), first);
  EXPECT_EQ(render::prepareSmoothSurface(other)->GetNumberOfPoints(), vtkIdType(other->verticesLps.size()));
}

}  // namespace
