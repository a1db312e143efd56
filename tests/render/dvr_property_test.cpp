// The DVR's volume property from a scene, against the scene's transfer function itself:
// what VTK is told to draw is what picking::TransferFunction says, at every value.
#include <gtest/gtest.h>

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include "picking/transfer_function.h"
#include "render/dvr_config.h"

namespace {

picking::Scene sceneWith(picking::TransferFunction tf) {
  picking::Scene scene;
  scene.tf = std::move(tf);
  return scene;
}

TEST(DvrProperty, OpacityAndColourFollowTheTransferFunctionAtEveryValue) {
  for (const std::string& name : picking::presetNames()) {
    const picking::Scene scene = sceneWith(picking::preset(name));
    const picking::TransferFunction& tf = scene.tf;
    vtkSmartPointer<vtkVolumeProperty> property = render::volumePropertyFor(scene);
    vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
    vtkColorTransferFunction* colour = property->GetRGBTransferFunction();
    for (double v = -1200; v <= 3200; v += 7.3) {
      EXPECT_NEAR(opacity->GetValue(v), tf.scalarOpacity(v), 1e-9) << name << " at " << v;
      double rgb[3];
      colour->GetColor(v, rgb);
      if (tf.color.empty()) {  // no colour: white
        for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(rgb[ch], 1.0) << name;
        continue;
      }
      // The TF's colour points, linear between them, clamped outside.
      const auto& c = tf.color;
      std::array<double, 3> expected{c.front()[1], c.front()[2], c.front()[3]};
      if (v >= c.back()[0]) expected = {c.back()[1], c.back()[2], c.back()[3]};
      for (size_t k = 1; k < c.size(); ++k)
        if (v >= c[k - 1][0] && v < c[k][0]) {
          const double t = (v - c[k - 1][0]) / (c[k][0] - c[k - 1][0]);
          for (int ch = 0; ch < 3; ++ch) expected[ch] = c[k - 1][ch + 1] + t * (c[k][ch + 1] - c[k - 1][ch + 1]);
        }
      for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(rgb[ch], expected[ch], 1e-6) << name << " at " << v;
    }
    EXPECT_DOUBLE_EQ(property->GetScalarOpacityUnitDistance(), tf.opacityUnitDistanceMm) << name;
  }
}

TEST(DvrProperty, GradientOpacityOnlyWhenTheSceneAsksAndTheTfHasOne) {
  picking::TransferFunction tf = picking::preset("ct-bone");
  tf.gradientOpacity.points = {{0, 0.0}, {50, 0.5}, {200, 1.0}};
  picking::Scene scene = sceneWith(tf);
  scene.gradientOpacity = false;
  EXPECT_TRUE(render::volumePropertyFor(scene)->GetDisableGradientOpacity());
  scene.gradientOpacity = true;
  vtkSmartPointer<vtkVolumeProperty> property = render::volumePropertyFor(scene);
  ASSERT_FALSE(property->GetDisableGradientOpacity());
  for (double g : {0.0, 20.0, 50.0, 125.0, 300.0})
    EXPECT_NEAR(property->GetGradientOpacity()->GetValue(g), tf.gradientOpacity(g), 1e-9) << g;
  scene.tf.gradientOpacity.points.clear();  // asked for, but nothing to apply
  EXPECT_TRUE(render::volumePropertyFor(scene)->GetDisableGradientOpacity());
}

TEST(DvrProperty, ShadingOnlyForCompositeAndOnlyWhenTheTfAsks) {
  picking::Scene scene = sceneWith(picking::preset("ct-bone"));
  scene.tf.shade = false;
  EXPECT_FALSE(render::volumePropertyFor(scene)->GetShade());
  scene.tf.shade = true;
  EXPECT_TRUE(render::volumePropertyFor(scene)->GetShade());
  scene.blend = picking::BlendMode::MaximumIntensity;
  EXPECT_FALSE(render::volumePropertyFor(scene)->GetShade());
}

}  // namespace
