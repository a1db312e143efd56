// The VTK adapter layer on its own, without a display: zero-copy wrapping and the model->LPS matrix
// (render/vtk_volume), the mapper/property built from a Scene (render/dvr_config), and the
// click -> device pixel -> ray conversion the GUI's pick uses (render/pick_camera).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>

#include "picking/ray.h"
#include "render/dvr_config.h"
#include "render/renderer_choice.h"
#include "render/pick_camera.h"
#include "render/vtk_volume.h"

namespace {

using core::Vec3;

std::shared_ptr<io::Volume> smallVolume(const std::array<double, 9>& direction) {
  auto v = std::make_shared<io::Volume>();
  v->grid.dims = {4, 3, 2};
  v->grid.spacingMm = {0.5, 0.8, 2.5};
  v->grid.originLps = {-10, 20, 5};
  v->grid.direction = direction;
  v->int16Voxels.resize(24);
  for (int n = 0; n < 24; ++n) v->int16Voxels[n] = static_cast<int16_t>(10 * n);
  return v;
}

Vec3 apply(vtkMatrix4x4* m, Vec3 p) {
  const double in[4] = {p.x, p.y, p.z, 1};
  double out[4];
  m->MultiplyPoint(in, out);
  return {out[0], out[1], out[2]};
}

void expectNear(Vec3 a, Vec3 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(VtkVolume, SharesTheVoxelsAndKeepsTheVolumeAliveThroughTheImage) {
  auto volume = smallVolume({1, 0, 0, 0, 1, 0, 0, 0, 1});
  std::weak_ptr<io::Volume> watch = volume;
  vtkSmartPointer<vtkImageData> image;
  {
    render::VtkVolume wrapped = render::wrapVolume(volume);
    EXPECT_EQ(wrapped.image->GetPointData()->GetScalars()->GetVoidPointer(0), volume->data());
    EXPECT_EQ(wrapped.image->GetScalarComponentAsDouble(3, 2, 1, 0), 10.0 * (3 + 4 * (2 + 3 * 1)));
    const double* spacing = wrapped.image->GetSpacing();
    EXPECT_EQ(spacing[2], 2.5);
    EXPECT_EQ(wrapped.image->GetOrigin()[0], 0.0);
    image = wrapped.image;
  }
  volume.reset();
  EXPECT_FALSE(watch.expired()) << "the image's array must hold the volume";
  // A shallow copy (as pipeline outputs make) shares the memory and so the lease.
  vtkSmartPointer<vtkDataArray> copy;
  copy.TakeReference(image->GetPointData()->GetScalars()->NewInstance());
  copy->ShallowCopy(image->GetPointData()->GetScalars());
  image = nullptr;
  EXPECT_FALSE(watch.expired()) << "a shallow copy still points into the voxels";
  EXPECT_EQ(copy->GetTuple1(5), 50.0);
  copy = nullptr;
  EXPECT_TRUE(watch.expired()) << "releasing the last array must release the volume";
}

TEST(VtkVolume, ModelToLpsMatchesTheDicomGeometryEvenWhenSheared) {
  const double tilt = 0.3;  // gantry tilt carried as a shear of the k axis
  auto volume = smallVolume({0, 0, 1, 1, 0, std::sin(tilt), 0, 1, std::cos(tilt)});
  render::VtkVolume wrapped = render::wrapVolume(volume);
  const core::Grid& g = volume->grid;
  for (Vec3 ijk : {Vec3{0, 0, 0}, Vec3{3, 2, 1}, Vec3{1.5, 0.25, 0.75}}) {
    const Vec3 model{ijk.x * g.spacingMm[0], ijk.y * g.spacingMm[1], ijk.z * g.spacingMm[2]};
    // world = origin + direction * (spacing .* ijk), written out by hand.
    Vec3 lps{g.originLps[0], g.originLps[1], g.originLps[2]};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) lps[r] += g.direction[3 * r + c] * model[c];
    expectNear(apply(wrapped.modelToLps, model), lps, 1e-12);
    expectNear(apply(wrapped.lpsToModel, lps), model, 1e-12);
  }
  // Reslice axes: the plane origin lands at its model coordinates.
  const Vec3 originLps{-9, 21, 6};
  vtkSmartPointer<vtkMatrix4x4> axes =
      render::resliceAxesInModel(wrapped, originLps, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  expectNear({axes->GetElement(0, 3), axes->GetElement(1, 3), axes->GetElement(2, 3)},
             apply(wrapped.lpsToModel, originLps), 1e-12);
}

TEST(VtkVolume, RejectsAnEmptyVolume) {
  EXPECT_THROW(render::wrapVolume(std::make_shared<io::Volume>()), std::invalid_argument);
}

TEST(DvrConfig, EnablesOnlyWhatTheSceneAsksFor) {
  auto volume = smallVolume({1, 0, 0, 0, 1, 0, 0, 0, 1});
  render::VtkVolume wrapped = render::wrapVolume(volume);
  picking::Scene scene;
  scene.tf.scalarOpacity.points = {{0, 0.0}, {100, 0.4}, {200, 0.9}};
  scene.tf.opacityUnitDistanceMm = 2.0;
  scene.sampleDistanceMm = 0.3;
  render::DvrPipeline dvr = render::makeDvr(wrapped, scene);
  EXPECT_FLOAT_EQ(dvr.mapper->GetSampleDistance(), 0.3f);
  EXPECT_FALSE(dvr.mapper->GetAutoAdjustSampleDistances());
  EXPECT_FALSE(dvr.mapper->GetUseJittering());
  EXPECT_EQ(dvr.mapper->GetBlendMode(), vtkVolumeMapper::COMPOSITE_BLEND);
  EXPECT_FALSE(dvr.mapper->GetCropping());
  EXPECT_EQ(dvr.mapper->GetClippingPlanes(), nullptr);
  EXPECT_FALSE(dvr.property->GetShade());
  EXPECT_TRUE(dvr.property->GetDisableGradientOpacity());
  EXPECT_EQ(dvr.property->GetInterpolationType(), VTK_LINEAR_INTERPOLATION);
  EXPECT_DOUBLE_EQ(dvr.property->GetScalarOpacityUnitDistance(), 2.0);
  EXPECT_DOUBLE_EQ(dvr.property->GetScalarOpacity()->GetValue(150), scene.tf.scalarOpacity(150));
  EXPECT_EQ(dvr.volume->GetUserMatrix()->GetElement(0, 3), -10.0);

  scene.blend = picking::BlendMode::MaximumIntensity;
  scene.croppingIndex = std::array<double, 6>{1, 2, 0, 2, 0, 1};
  scene.clipPlanes = {{{0, 0, 0}, {0, 0, 1}}};
  scene.tf.shade = true;  // shading is for composite only
  render::configureDvr(dvr, wrapped, scene);
  EXPECT_EQ(dvr.mapper->GetBlendMode(), vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  EXPECT_TRUE(dvr.mapper->GetCropping());
  EXPECT_DOUBLE_EQ(dvr.mapper->GetCroppingRegionPlanes()[0], 0.5);  // index 1 * 0.5 mm
  EXPECT_DOUBLE_EQ(dvr.mapper->GetCroppingRegionPlanes()[3], 1.6);
  ASSERT_NE(dvr.mapper->GetClippingPlanes(), nullptr);
  EXPECT_EQ(dvr.mapper->GetClippingPlanes()->GetNumberOfItems(), 1);
  EXPECT_FALSE(dvr.property->GetShade());
  // The shader fix for VTK 9.1's plane conversion: one replacement per enabled feature, kept
  // (not rebuilt) while the features stay the same.
  vtkShaderProperty* shaders = dvr.volume->GetShaderProperty();
  EXPECT_EQ(shaders->GetNumberOfShaderReplacements(), 2);
  const vtkMTimeType before = shaders->GetMTime();
  scene.tf.opacityUnitDistanceMm = 3.0;
  render::configureDvr(dvr, wrapped, scene);
  EXPECT_EQ(shaders->GetMTime(), before);
  scene.clipPlanes.clear();
  render::configureDvr(dvr, wrapped, scene);
  EXPECT_EQ(shaders->GetNumberOfShaderReplacements(), 1);
  EXPECT_EQ(dvr.mapper->GetClippingPlanes(), nullptr);
}

// Issue 24: the scene's renderer picks the mapper; the CPU ray caster gets the scene's
// sampling for the still frame and VTK's level of detail only while interacting.
TEST(DvrConfig, CpuRayCasterFromTheScene) {
  auto volume = smallVolume({1, 0, 0, 0, 1, 0, 0, 0, 1});
  render::VtkVolume wrapped = render::wrapVolume(volume);
  picking::Scene scene;
  scene.tf.scalarOpacity.points = {{0, 0.0}, {100, 0.4}, {200, 0.9}};
  scene.sampleDistanceMm = 0.3;
  scene.renderer = picking::Renderer::Cpu;
  scene.croppingIndex = std::array<double, 6>{1, 2, 0, 2, 0, 1};
  scene.clipPlanes = {{{0, 0, 0}, {0, 0, 1}}};
  render::DvrPipeline dvr = render::makeDvr(wrapped, scene);
  ASSERT_NE(dvr.cpuMapper, nullptr);
  EXPECT_EQ(dvr.mapper, nullptr);
  EXPECT_EQ(dvr.active(), dvr.cpuMapper.Get());
  EXPECT_EQ(dvr.volume->GetMapper(), dvr.cpuMapper.Get());
  EXPECT_FLOAT_EQ(dvr.cpuMapper->GetSampleDistance(), 0.3f);
  EXPECT_FLOAT_EQ(dvr.cpuMapper->GetInteractiveSampleDistance(), 0.6f);
  EXPECT_FLOAT_EQ(dvr.cpuMapper->GetImageSampleDistance(), 1.0f);
  EXPECT_FALSE(dvr.cpuMapper->GetAutoAdjustSampleDistances());
  EXPECT_TRUE(dvr.cpuMapper->GetCropping());
  EXPECT_DOUBLE_EQ(dvr.cpuMapper->GetCroppingRegionPlanes()[0], 0.5);
  ASSERT_NE(dvr.cpuMapper->GetClippingPlanes(), nullptr);
  EXPECT_EQ(dvr.volume->GetShaderProperty()->GetNumberOfShaderReplacements(), 0);  // the GPU fix only
  EXPECT_TRUE(dvr.refused.empty());
  render::setInteractiveLod(dvr, true);
  EXPECT_TRUE(dvr.cpuMapper->GetAutoAdjustSampleDistances());
  render::setInteractiveLod(dvr, false);
  EXPECT_FALSE(dvr.cpuMapper->GetAutoAdjustSampleDistances());
  EXPECT_FLOAT_EQ(dvr.cpuMapper->GetImageSampleDistance(), 1.0f);

  scene.renderer = picking::Renderer::Gpu;  // back: the GPU mapper, with its shader fix
  render::configureDvr(dvr, wrapped, scene);
  ASSERT_NE(dvr.mapper, nullptr);
  EXPECT_EQ(dvr.cpuMapper, nullptr);
  EXPECT_EQ(dvr.volume->GetMapper(), dvr.mapper.Get());
  EXPECT_EQ(dvr.volume->GetShaderProperty()->GetNumberOfShaderReplacements(), 2);
}

TEST(RendererChoice, AutoTakesTheCpuRayCasterOnSoftwareOpenGl) {
  using render::RendererChoice;
  for (const char* gl : {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "Google SwiftShader",
                         "Software Rasterizer", "Mesa LLVMPIPE"})
    EXPECT_EQ(render::decideRenderer(RendererChoice::Auto, gl).renderer, picking::Renderer::Cpu) << gl;
  for (const char* gl : {"NVIDIA H100 PCIe/PCIe/SSE2", "AMD Radeon RX 6800 (radeonsi, navi21)", ""})
    EXPECT_EQ(render::decideRenderer(RendererChoice::Auto, gl).renderer, picking::Renderer::Gpu) << gl;
  EXPECT_EQ(render::decideRenderer(RendererChoice::Gpu, "llvmpipe").renderer, picking::Renderer::Gpu);
  EXPECT_EQ(render::decideRenderer(RendererChoice::Cpu, "NVIDIA").renderer, picking::Renderer::Cpu);
  EXPECT_NE(render::decideRenderer(RendererChoice::Auto, "llvmpipe").reason.find("software"), std::string::npos);
  EXPECT_EQ(render::parseRendererChoice("cpu"), RendererChoice::Cpu);
  EXPECT_EQ(render::parseRendererChoice("auto"), RendererChoice::Auto);
  EXPECT_FALSE(render::parseRendererChoice("vulkan"));
}

class PickCamera : public ::testing::Test {
 protected:
  void SetUp() override {
    window->SetSize(200, 100);  // device pixels
    window->AddRenderer(renderer);
    vtkCamera* c = renderer->GetActiveCamera();
    c->SetPosition(0, -300, 0);
    c->SetFocalPoint(0, 0, 0);
    c->SetViewUp(0, 0, 1);
    c->SetViewAngle(40);
  }
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
};

TEST_F(PickCamera, ClickInLogicalPixelsHitsTheDevicePixelCentre) {
  picking::Ray ray;
  ASSERT_TRUE(render::rayForClick(renderer, 2.0, 10.3, 20.7, ray));  // device (20.6, 41.4)
  picking::Camera cam;
  cam.positionLps = {0, -300, 0};
  cam.focalPointLps = {0, 0, 0};
  cam.viewUp = {0, 0, 1};
  cam.viewAngleDeg = 40;
  const picking::Ray expected = picking::rayThroughPixel(cam, 200, 100, 20.5, 41.5);
  expectNear(ray.originLps, expected.originLps, 1e-9);
  expectNear(core::normalized(ray.direction), core::normalized(expected.direction), 1e-12);
  // Left of centre and above it: -x (L is +x, the camera looks along +y) and +z.
  EXPECT_LT(ray.direction.x, 0);
  EXPECT_GT(ray.direction.z, 0);
}

TEST_F(PickCamera, ViewportOffsetsAndClicksOutsideTheViewport) {
  renderer->SetViewport(0.5, 0.0, 1.0, 0.5);  // right half, bottom half: 100 x 50 px
  picking::Ray ray;
  EXPECT_FALSE(render::rayForClick(renderer, 1.0, 40, 80, ray));   // in the left half
  EXPECT_FALSE(render::rayForClick(renderer, 1.0, 150, 20, ray));  // in the top half
  ASSERT_TRUE(render::rayForClick(renderer, 1.0, 150.9, 60.2, ray));
  const picking::Ray expected = render::rayThroughViewportPixel(renderer, 50, 10);
  expectNear(core::normalized(ray.direction), core::normalized(expected.direction), 1e-12);
  // The viewport's central pixel looks (almost) at the focal point.
  const picking::Ray centre = render::rayThroughViewportPixel(renderer, 50, 25);
  const Vec3 d = core::normalized(centre.direction);
  EXPECT_NEAR(d.y, 1.0, 1e-3);
}

}  // namespace
