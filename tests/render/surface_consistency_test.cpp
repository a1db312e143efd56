// Translucent surfaces inside the DVR (the paper's 4.4): the image VTK draws (ray-cast volume
// plus translucent polydata actors) against the picker's compositing of volume samples and
// surface crossings along the ray through each pixel centre.
//
// The volume is white and the surfaces pure red, unlit, on black: the red channel is the
// pixel's total accumulated opacity (picker: final_opacity), the green channel the volume's
// share alone (picker: final_opacity minus every crossing's share), so green tells whether
// the volume behind a surface is attenuated by it and the volume in front is not: the depth
// order. Modes: dual depth peeling with volumes (render::enableTranslucentSurfacesInVolume,
// asserted) and VTK's default without peeling (measured and printed only).
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "picking/pick.h"
#include "render/dvr_config.h"
#include "render/pick_camera.h"
#include "render/surface_actor.h"
#include "render/vtk_volume.h"
#include "tests/picking/icosphere.h"
#include "tests/render/smooth_phantom.h"

namespace {

using core::Vec3;

constexpr int kWidthPx = 144, kHeightPx = 112;
constexpr int kSilhouetteLevels = 10;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(p * v.size())) - 1)];
}
double fractionWithin(const std::vector<double>& v, double levels) {
  if (v.empty()) return 0;
  return double(std::count_if(v.begin(), v.end(), [&](double e) { return e <= levels; })) / v.size();
}

struct Image {
  std::vector<unsigned char> r, g;  // row 0 = top
  int at(const std::vector<unsigned char>& c, int i, int j) const { return c[static_cast<size_t>(j) * kWidthPx + i]; }
};

struct Stats {
  std::vector<double> red, green;  // |rendered - predicted| in 1/255, away from silhouettes
  std::vector<double> surfaceRed, surfaceGreen;  // the same, pixels whose ray crosses a surface
  int surfacePixels = 0, silhouettePixels = 0;
};

class SurfaceConsistency : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X display (scripts/test starts Xvfb)";
  }
};

TEST_P(SurfaceConsistency, RenderedPixelsMatchPickerCompositingWithSurfaces) {
  const bool peeling = GetParam();
  core::Grid grid;
  grid.dims = {48, 48, 30};
  const std::shared_ptr<io::Volume> volume = consistency::smoothVolume(grid);
  const render::VtkVolume data = render::wrapVolume(volume);

  picking::Scene scene;
  scene.volume = volume->view();
  scene.tf.name = "surface-consistency";
  scene.tf.scalarOpacity.points = {{-1000, 0.0}, {-600, 0.0}, {0, 0.03}, {400, 0.08}, {1200, 0.3}};
  scene.tf.color = {{-1000, 1, 1, 1}, {3000, 1, 1, 1}};
  scene.tf.opacityUnitDistanceMm = 1.0;
  scene.sampleDistanceMm = 0.5;
  // A shell through the central blobs (volume in front, between and behind its two
  // crossings), and a smaller sphere that sticks out of the box's top face.
  const Vec3 centre = volume->grid.centreLps();
  scene.surfaces.push_back({std::make_shared<picking::TriangleMesh>(picking_test::icosphere(centre + Vec3{2, -1, 1}, 10, 4)),
                            0.35, {1, 0, 0}, "shell"});
  scene.surfaces.push_back({std::make_shared<picking::TriangleMesh>(picking_test::icosphere(centre + Vec3{12, 4, 12}, 6, 4)),
                            0.6, {1, 0, 0}, "cap"});

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(kWidthPx, kHeightPx);
  window->AddRenderer(renderer);
  renderer->SetBackground(0, 0, 0);
  if (peeling) render::enableTranslucentSurfacesInVolume(renderer);
  render::DvrPipeline dvr = render::makeDvr(data, scene, render::max3dTextureSize(window));
  renderer->AddVolume(dvr.volume);
  for (const picking::Surface& s : scene.surfaces) renderer->AddActor(render::makeSurfaceActor(s, {false}));
  vtkCamera* c = renderer->GetActiveCamera();
  const Vec3 eye = centre + 130.0 * core::normalized({1.0, -0.6, 0.45});
  c->SetPosition(eye.x, eye.y, eye.z);
  c->SetFocalPoint(centre.x, centre.y, centre.z);
  c->SetViewUp(0, 0, 1);
  c->SetViewAngle(30);
  renderer->ResetCameraClippingRange();
  window->Render();
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window->GetPixelData(0, 0, kWidthPx - 1, kHeightPx - 1, 1, rgb);
  Image img;
  img.r.resize(kWidthPx * kHeightPx);
  img.g.resize(kWidthPx * kHeightPx);
  for (int y = 0; y < kHeightPx; ++y)
    for (int x = 0; x < kWidthPx; ++x) {
      const vtkIdType k = 3 * (static_cast<vtkIdType>(y) * kWidthPx + x);
      img.r[static_cast<size_t>(kHeightPx - 1 - y) * kWidthPx + x] = rgb->GetValue(k);
      img.g[static_cast<size_t>(kHeightPx - 1 - y) * kWidthPx + x] = rgb->GetValue(k + 1);
    }

  const picking::Picker picker(scene);
  picking::PickOptions o;
  o.wantIntervals = true;
  Stats st;
  std::ofstream csv(std::string(SIGHTLINE_BINARY_DIR) + "/surface_consistency_" + (peeling ? "peeling" : "default") +
                    ".csv");
  csv << "i,j,rendered_r,predicted_r,rendered_g,predicted_g,crossings,silhouette\n";
  for (int j = 0; j < kHeightPx; ++j)
    for (int i = 0; i < kWidthPx; ++i) {
      int edge = 0;
      const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
      for (int n = 0; n < 4; ++n) {
        const int x = i + di[n], y = j + dj[n];
        if (x >= 0 && y >= 0 && x < kWidthPx && y < kHeightPx)
          for (const auto* ch : {&img.r, &img.g})
            edge = std::max(edge, std::abs(img.at(*ch, x, y) - img.at(*ch, i, j)));
      }
      const bool silhouette = edge > kSilhouetteLevels;
      const picking::Ray ray = render::rayThroughViewportPixel(renderer, i, j);
      const picking::PickResult p = picker.pick(ray, o);
      double surfaceShare = 0;
      for (const picking::Interval& iv : p.intervals)
        if (iv.surface >= 0) surfaceShare += iv.jump;
      const double predR = 255.0 * p.finalOpacity, predG = 255.0 * (p.finalOpacity - surfaceShare);
      const double errR = std::abs(img.at(img.r, i, j) - predR), errG = std::abs(img.at(img.g, i, j) - predG);
      csv << i << ',' << j << ',' << img.at(img.r, i, j) << ',' << predR << ',' << img.at(img.g, i, j) << ','
          << predG << ',' << p.surfaceCrossings << ',' << (silhouette ? 1 : 0) << '\n';
      if (silhouette) {
        ++st.silhouettePixels;
        continue;
      }
      if (p.surfaceCrossings > 0) {
        ++st.surfacePixels;
        st.surfaceRed.push_back(errR);
        st.surfaceGreen.push_back(errG);
      }
      st.red.push_back(errR);
      st.green.push_back(errG);
    }
  std::printf("[surfaces, %s] interior px %zu (%d crossing a surface), silhouette px %d | alpha (red) p50 %.2f "
              "p99 %.2f max %.2f within2 %.4f | volume share (green) p50 %.2f p99 %.2f max %.2f within2 %.4f\n",
              peeling ? "dual depth peeling" : "VTK default", st.red.size(), st.surfacePixels, st.silhouettePixels,
              percentile(st.red, 0.5), percentile(st.red, 0.99), percentile(st.red, 1.0), fractionWithin(st.red, 2),
              percentile(st.green, 0.5), percentile(st.green, 0.99), percentile(st.green, 1.0),
              fractionWithin(st.green, 2));
  std::printf("[surfaces, %s] pixels crossing a surface: alpha p50 %.2f p99 %.2f max %.2f | volume share p50 %.2f "
              "p99 %.2f max %.2f\n",
              peeling ? "dual depth peeling" : "VTK default", percentile(st.surfaceRed, 0.5),
              percentile(st.surfaceRed, 0.99), percentile(st.surfaceRed, 1.0), percentile(st.surfaceGreen, 0.5),
              percentile(st.surfaceGreen, 0.99), percentile(st.surfaceGreen, 1.0));
  EXPECT_GE(st.surfacePixels, 800) << "the surfaces must cover a good part of the image";
  // Total alpha is order-independent (1 - product of transparencies): both modes match it.
  EXPECT_LE(percentile(st.red, 0.99), 2.5);
  EXPECT_LE(percentile(st.surfaceRed, 0.99), 2.5);
  if (peeling) {
    // Measured (docs/wysiwyp-consistency.md, "Surfaces"): p99 2.1 overall, 3.4 behind surfaces.
    EXPECT_LE(percentile(st.green, 0.99), 3.0);
    EXPECT_LE(percentile(st.surfaceGreen, 0.99), 4.0);
    EXPECT_LE(percentile(st.surfaceGreen, 1.0), 6.0);
  } else {
    // Without peeling VTK draws the volume over every translucent surface, whatever the
    // depth: the colour is wrong wherever a surface is in front of the volume. Kept as a
    // test so that a VTK that fixes it is noticed.
    EXPECT_GT(percentile(st.surfaceGreen, 0.99), 50.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, SurfaceConsistency, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "dual_depth_peeling" : "vtk_default"; });

}  // namespace
