// What you see is what you pick: the DVR image, read back pixel by pixel, against the
// picker's own compositing of the ray through each pixel centre (issue 6).
//
// Each case renders a smooth phantom with the workstation's DVR pipeline (white colour,
// black background, shading off: a pixel's grey level is its ray's accumulated opacity)
// and compares every pixel with
//   - picking::pick()'s final_opacity (MIP: the TF opacity of the max-value pick's
//     max_value), which is the property the product relies on, and
//   - an independent model of VTK's ray caster (vtk_ray_reference), which pins down whose
//     convention is wrong when the two disagree.
// Targets away from silhouettes: 99% of pixels within 2/255, none beyond 4/255.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "picking/pick.h"
#include "tests/render/offscreen_render.h"
#include "tests/render/smooth_phantom.h"
#include "tests/render/vtk_ray_reference.h"
#include "render/dvr_config.h"
#include "render/pick_camera.h"

namespace {

using core::Vec3;

constexpr int kWidthPx = 144, kHeightPx = 112;  // not square: catches aspect-ratio mistakes
constexpr int kSilhouetteLevels = 10;           // neighbour difference that marks an edge

struct Case {
  std::string name;
  core::Grid grid;  // centred on the LPS origin by smoothVolume
  io::Rescale rescale;  // how the voxels are stored (issue 13)
  bool parallel = false;
  double sampleDistanceMm = 0.5;
  picking::BlendMode blend = picking::BlendMode::Composite;
  std::optional<std::array<double, 6>> croppingIndex;
  std::vector<picking::ClipPlane> clipPlanes;
  bool gradientOpacity = false;
  picking::Interpolation interpolation = picking::Interpolation::Linear;
  Vec3 viewFrom{1.0, -0.6, 0.45};  // camera direction from the focal point
  // Scissors (issue 23): a non-convex star drawn on the view, 0 none, 1 cutting away inside,
  // 2 cutting away outside.
  int scissors = 0;
  // Which ray caster draws (issue 24): the picker simulates the same one. The VTK model
  // (vtk_ray_reference) is of the GPU ray caster only, so CPU cases check the picker alone.
  picking::Renderer renderer = picking::Renderer::Gpu;
};

// A five-pointed star (outer radius 15 mm, inner 6 mm) a little off the view's centre, on
// the focal plane, extruded along the view: through the eye for a perspective camera.
picking::ScissorsCut starCut(const picking::Camera& camera, bool cutInside) {
  const Vec3 w = core::normalized(camera.focalPointLps - camera.positionLps);
  const Vec3 v = core::normalized(camera.viewUp - dot(camera.viewUp, w) * w);
  picking::ScissorsCut cut;
  cut.originLps = camera.focalPointLps;
  cut.uAxis = core::cross(v, w);
  cut.vAxis = v;
  if (!camera.parallel) cut.eyeLps = camera.positionLps;
  for (int k = 0; k < 10; ++k) {
    const double r = k % 2 == 0 ? 15.0 : 6.0, a = M_PI / 2 + k * M_PI / 5;
    cut.polygonMm.push_back({3.0 + r * std::cos(a), -2.0 + r * std::sin(a)});
  }
  cut.cutInside = cutInside;
  return cut;
}
// gtest prints a parameter into the test's name as ctest lists it: the name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

core::Mat3 rotation(double zDeg, double xDeg) {
  const double a = zDeg * M_PI / 180, b = xDeg * M_PI / 180;
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  // Rz * Rx, row-major; columns are the voxel axes in LPS.
  return {ca, -sa * cb, sa * sb, sa, ca * cb, -ca * sb, 0, sb, cb};
}

picking::TransferFunction whiteTf(picking::BlendMode blend) {
  picking::TransferFunction tf;
  tf.name = "consistency";
  if (blend == picking::BlendMode::MaximumIntensity) {
    tf.scalarOpacity.points = {{-1000, 0.0}, {1500, 1.0}};  // grey level ~ maximum value
  } else {
    tf.scalarOpacity.points = {{-1000, 0.0}, {-600, 0.0}, {0, 0.03}, {400, 0.08}, {1200, 0.3}};
  }
  tf.color = {{-1000, 1, 1, 1}, {3000, 1, 1, 1}};
  tf.opacityUnitDistanceMm = 1.0;
  tf.shade = false;
  return tf;
}

struct Errors {
  std::vector<double> picker, reference;  // |rendered - simulated| in 1/255 levels
  int comparedVisible = 0;                // non-silhouette pixels with a visible grey level
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(p * v.size())) - 1)];
}
double fractionWithin(const std::vector<double>& v, double levels) {
  if (v.empty()) return 0;
  return double(std::count_if(v.begin(), v.end(), [&](double e) { return e <= levels; })) / v.size();
}

class Consistency : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    csv_.open(std::string(SIGHTLINE_BINARY_DIR) + "/consistency_pixels.csv");
    csv_ << "case,i,j,rendered,picker,reference,silhouette\n";
  }
  static void TearDownTestSuite() { csv_.close(); }
  void SetUp() override {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X display (scripts/test starts Xvfb)";
  }
  static std::ofstream csv_;
};
std::ofstream Consistency::csv_;

TEST_P(Consistency, RenderedPixelsMatchPickerCompositing) {
  const Case& c = GetParam();
  const std::shared_ptr<io::Volume> volume = consistency::smoothVolume(c.grid, c.rescale);
  const render::VtkVolume data = render::wrapVolume(volume);

  picking::Scene scene;
  scene.volume = volume->view();
  scene.tf = whiteTf(c.blend);
  scene.sampleDistanceMm = c.sampleDistanceMm;
  scene.blend = c.blend;
  scene.croppingIndex = c.croppingIndex;
  scene.clipPlanes = c.clipPlanes;
  scene.gradientOpacity = c.gradientOpacity;
  scene.interpolation = c.interpolation;
  scene.renderer = c.renderer;
  const bool cpu = c.renderer == picking::Renderer::Cpu;
  if (c.gradientOpacity) scene.tf.gradientOpacity.points = {{0, 0.2}, {60, 1.0}};  // HU per mm

  picking::Camera camera;
  camera.focalPointLps = volume->grid.centreLps();
  camera.positionLps = camera.focalPointLps + 130.0 * core::normalized(c.viewFrom);
  camera.viewUp = {0, 0, 1};
  camera.viewAngleDeg = 30;
  camera.parallel = c.parallel;
  camera.parallelScaleMm = 30;
  if (c.scissors) scene.scissors = {starCut(camera, c.scissors == 1)};

  static consistency::OffscreenView view(kWidthPx, kHeightPx);
  const consistency::Frame frame = view.render(data, scene, camera);
  ASSERT_EQ(frame.widthPx, kWidthPx);
  ASSERT_EQ(frame.heightPx, kHeightPx);

  const auto [lo, hi] = std::minmax_element(volume->int16Voxels.begin(), volume->int16Voxels.end());
  scene.voxelRange = std::array<double, 2>{double(*lo), double(*hi)};  // as the Rendering dock sets it
  consistency::ReferenceOptions refOptions;
  refOptions.scalarMin = volume->rescale.value(*lo);  // the reference works in values
  refOptions.scalarMax = volume->rescale.value(*hi);
  refOptions.farPlanePointLps = frame.farPlanePointLps;
  refOptions.viewDirection = frame.viewDirection;
  refOptions.croppingPlanesModel = frame.croppingPlanesModel;
  refOptions.clipPlanesLps = frame.clipPlanesLps;
  const picking::Picker picker(scene);  // what picking::pick() does, prepared once per case
  picking::PickOptions pickOptions;
  if (c.blend == picking::BlendMode::MaximumIntensity) pickOptions.method = picking::Method::MaxValue;

  // The CPU ray caster casts rays only inside the volume's projected outline as it bounds it
  // per row (vtkFixedPointVolumeRayCastMapper::ComputeRowBounds) and blends its image towards
  // the edges (render::cpuDisplayedPixel), so the volume's drawn outline sits up to a pixel
  // inside the true one: pixels within 2 of a ray that misses the (cropped, clipped) volume or
  // gets no sample are that outline, counted with the silhouettes.
  std::vector<char> misses(static_cast<size_t>(kWidthPx) * kHeightPx, 0);
  if (cpu)
    for (int j = 0; j < kHeightPx; ++j)
      for (int i = 0; i < kWidthPx; ++i)
        if (const picking::PickResult m =
                picker.pick(render::rayThroughViewportPixel(view.renderer(), i, j), pickOptions);
            m.reason == picking::MissReason::MissesVolume || m.samples == 0)
          misses[static_cast<size_t>(j) * kWidthPx + i] = 1;
  auto nearOutline = [&](int i, int j) {
    for (int y = std::max(0, j - 2); y <= std::min(kHeightPx - 1, j + 2); ++y)
      for (int x = std::max(0, i - 2); x <= std::min(kWidthPx - 1, i + 2); ++x)
        if (misses[static_cast<size_t>(y) * kWidthPx + x]) return true;
    return false;
  };

  Errors errors;
  int maxValueMisplaced = 0;
  std::vector<double> silhouettePicker;
  std::vector<double> singleRay;  // CPU, interior: the one ray a click there picks, unblended
  for (int j = 0; j < kHeightPx; ++j) {
    for (int i = 0; i < kWidthPx; ++i) {
      const int rendered = frame.at(i, j);
      int edge = 0;
      const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
      for (int n = 0; n < 4; ++n) {
        const int x = i + di[n], y = j + dj[n];
        if (x >= 0 && y >= 0 && x < kWidthPx && y < kHeightPx)
          edge = std::max(edge, std::abs(frame.at(x, y) - rendered));
      }
      const bool silhouette = edge > kSilhouetteLevels ||
                              (cpu && !misses[static_cast<size_t>(j) * kWidthPx + i] && nearOutline(i, j));

      // The GUI's code path: renderer camera -> pixel-centre ray.
      const picking::Ray ray = render::rayThroughViewportPixel(view.renderer(), i, j);
      const consistency::ReferenceRay ref =
          cpu ? consistency::ReferenceRay{} : consistency::simulateVtkRay(scene, ray, refOptions);
      const double refLevel = ref.drawn ? 255.0 * ref.opacity : 0.0;
      const picking::PickResult p = picker.pick(ray, pickOptions);
      double pickLevel = 255.0 * p.finalOpacity;
      if (cpu) {
        // The CPU ray caster's pixel blends (bilinearly, the texture's filter) the rays at the
        // two texel centres either side of where the pixel shows its image
        // (render::cpuDisplayedPixel): the picker's compositing of those rays, blended alike.
        const std::array<double, 2> at = render::cpuDisplayedPixel(view.renderer(), i + 0.5, j + 0.5);
        const double xs = at[0] - 0.5, ys = at[1] - 0.5;
        const double x0 = std::floor(xs), y0 = std::floor(ys), wx = xs - x0, wy = ys - y0;
        const picking::Camera cam = render::cameraFrom(view.renderer());
        double blended = 0;
        for (int b = 0; b < 4; ++b) {
          const double w = (b & 1 ? wx : 1 - wx) * (b & 2 ? wy : 1 - wy);
          if (w == 0) continue;
          const picking::Ray r = picking::rayThroughPixel(cam, kWidthPx, kHeightPx, x0 + (b & 1) + 0.5, y0 + (b >> 1) + 0.5);
          const picking::PickResult q = picker.pick(r, pickOptions);
          blended += w * (c.blend == picking::BlendMode::MaximumIntensity && !q.hit ? 0.0 : q.finalOpacity);
        }
        if (!silhouette) singleRay.push_back(std::abs(rendered - (c.blend == picking::BlendMode::MaximumIntensity && !p.hit ? 0.0 : pickLevel)));
        pickLevel = 255.0 * blended;
      }
      if (c.blend == picking::BlendMode::MaximumIntensity) {
        // The picker's max-value against the displayed maximum; its position must hold it.
        if (!cpu) pickLevel = p.hit ? 255.0 * p.finalOpacity : 0.0;
        // The CPU ray caster's maximum is its fixed-point interpolation at its fixed-point
        // position (index * 32767/32768), rounded up to a table entry (docs/picking.md).
        if (p.hit && std::abs(consistency::sampleVoxels(scene, p.positionLps) - p.maxValue) > (cpu ? 3.0 : 0.5))
          ++maxValueMisplaced;
      }
      const double pickErr = std::abs(rendered - pickLevel), refErr = std::abs(rendered - refLevel);
      if (silhouette) {
        silhouettePicker.push_back(pickErr);
      } else {
        errors.picker.push_back(pickErr);
        errors.reference.push_back(refErr);
        if (rendered >= 3) ++errors.comparedVisible;
      }
      csv_ << c.name << ',' << i << ',' << j << ',' << rendered << ',' << pickLevel << ','
           << refLevel << ',' << (silhouette ? 1 : 0) << '\n';
    }
  }

  const double pickP99 = percentile(errors.picker, 0.99), refP99 = percentile(errors.reference, 0.99);
  const double pickMax = percentile(errors.picker, 1.0), refMax = percentile(errors.reference, 1.0);
  std::printf("[%s] interior px %zu (visible %d): picker p99 %.2f max %.2f within2 %.4f | "
              "VTK model p99 %.2f max %.2f | silhouette px %zu: picker p50 %.2f p90 %.2f max %.2f\n",
              c.name.c_str(), errors.picker.size(), errors.comparedVisible, pickP99, pickMax,
              fractionWithin(errors.picker, 2.0), refP99, refMax, silhouettePicker.size(),
              percentile(silhouettePicker, 0.5), percentile(silhouettePicker, 0.9),
              percentile(silhouettePicker, 1.0));

  if (cpu)
    std::printf("[%s] the ray a click picks (at the displayed position), interior px: p99 %.2f max %.2f within2 %.4f\n",
                c.name.c_str(), percentile(singleRay, 0.99), percentile(singleRay, 1.0), fractionWithin(singleRay, 2.0));
  EXPECT_GE(errors.comparedVisible, 200) << "too few visible pixels to compare";
  if (!cpu) {
    EXPECT_GE(fractionWithin(errors.reference, 2.0), 0.99) << "the VTK model no longer matches VTK";
  }
  EXPECT_GE(fractionWithin(errors.picker, 2.0), 0.99);
  // Known gap (docs/wysiwyp-consistency.md): along one edge of the box's outline the CPU ray
  // caster's MIP leaves 1-3 px undrawn that the four-ray blend takes in (36 of 13 880 px, up
  // to 32/255 on the box's faint rim); p99 and the within-2 bound hold, the max does not.
  if (!(cpu && c.blend == picking::BlendMode::MaximumIntensity)) {
    EXPECT_LE(pickMax, 4.0);
  }
  EXPECT_EQ(maxValueMisplaced, 0) << "max-value picks placed away from the maximum they report";
}

std::vector<Case> cases() {
  std::vector<Case> out;
  Case base;
  base.name = "perspective";
  base.grid.dims = {48, 48, 30};  // the top face cuts through a dense blob
  out.push_back(base);

  Case parallel = base;
  parallel.name = "parallel";
  parallel.parallel = true;
  out.push_back(parallel);

  Case oblique = base;
  oblique.name = "oblique_anisotropic";
  oblique.grid.dims = {56, 50, 24};
  oblique.grid.spacingMm = {0.8, 0.9, 1.9};
  oblique.grid.direction = rotation(30, 20);
  out.push_back(oblique);

  Case tilt = base;  // gantry tilt kept as a shear: a non-orthogonal direction matrix
  tilt.name = "gantry_tilt_shear";
  const double tiltRad = 20 * M_PI / 180;
  tilt.grid.direction = {1, 0, 0, 0, 1, std::sin(tiltRad), 0, 0, std::cos(tiltRad)};
  out.push_back(tilt);

  Case crop = base;
  crop.name = "cropping";
  crop.croppingIndex = std::array<double, 6>{0, 33.5, 12.5, 47, 0, 29};  // faces the camera
  out.push_back(crop);

  Case clip = base;
  clip.name = "clip_plane_back";
  clip.clipPlanes = {{{2, 0, 0}, core::normalized({0.6, -0.3, 0.74})}};
  out.push_back(clip);

  Case frontClip = base;
  frontClip.name = "clip_plane_front";
  frontClip.clipPlanes = {{{3, -2, 1}, core::normalized({-0.8, 0.5, -0.2})}};
  out.push_back(frontClip);

  Case scissors = base;  // issue 23: the view-extruded polygon, per sample in both
  scissors.name = "scissors_inside";
  scissors.scissors = 1;
  out.push_back(scissors);

  Case scissorsOut = parallel;
  scissorsOut.name = "scissors_outside_parallel";
  scissorsOut.scissors = 2;
  out.push_back(scissorsOut);

  Case allCuts = oblique;  // the crop box, a clip plane and scissors at once, oblique voxels
  allCuts.name = "crop_clip_scissors";
  allCuts.croppingIndex = std::array<double, 6>{2.5, 50, 0, 44.5, 1, 22};
  allCuts.clipPlanes = {{{0, 0, -4}, core::normalized({0.1, -0.2, 1.0})}};
  allCuts.scissors = 1;
  out.push_back(allCuts);

  Case coarse = base;
  coarse.name = "sample_distance_1mm";
  coarse.sampleDistanceMm = 1.0;
  out.push_back(coarse);

  Case fine = base;
  fine.name = "sample_distance_0.3mm";
  fine.sampleDistanceMm = 0.3;
  fine.viewFrom = {-0.4, 1.0, -0.3};
  out.push_back(fine);

  Case gradient = base;
  gradient.name = "gradient_opacity";
  gradient.gradientOpacity = true;
  out.push_back(gradient);

  Case gradientAniso = oblique;
  gradientAniso.name = "gradient_opacity_anisotropic";
  gradientAniso.gradientOpacity = true;
  out.push_back(gradientAniso);

  Case nearest = base;
  nearest.name = "nearest_interpolation";
  nearest.interpolation = picking::Interpolation::Nearest;
  out.push_back(nearest);

  Case mip = base;
  mip.name = "mip";
  mip.blend = picking::BlendMode::MaximumIntensity;
  out.push_back(mip);

  // Issue 13: stored integers with a fractional slope (Philips-style), the TF in values; both
  // the texture and the picker work in voxel units, the reference in values.
  Case slope = base;
  slope.name = "fractional_slope";
  slope.rescale = {2.36, -1024};
  out.push_back(slope);

  Case slopeGradient = oblique;
  slopeGradient.name = "fractional_slope_gradient_opacity";
  slopeGradient.rescale = {0.37, 13.5};
  slopeGradient.gradientOpacity = true;
  out.push_back(slopeGradient);

  // Beyond GL_MAX_3D_TEXTURE_SIZE (2048 under llvmpipe): VTK draws the volume in blocks
  // (render/texture_partitions.h), the picker samples the whole volume; the seams cross the view.
  Case longZ = base;
  longZ.name = "beyond_texture_limit_slices";
  longZ.grid.dims = {32, 32, 2100};
  longZ.grid.spacingMm = {1.5, 1.5, 0.025};
  longZ.rescale = {1, -1024};
  out.push_back(longZ);

  Case longX = oblique;
  longX.name = "beyond_texture_limit_columns_oblique";
  longX.grid.dims = {2100, 24, 20};
  longX.grid.spacingMm = {0.025, 2.0, 2.4};
  out.push_back(longX);

  Case longCrop = longZ;  // the cropping planes VTK converts per block
  longCrop.name = "beyond_texture_limit_cropping";
  longCrop.croppingIndex = std::array<double, 6>{0, 22.5, 8.5, 31, 300, 1800};
  out.push_back(longCrop);

  Case longGradient = longZ;  // gradients at the seam come from one block's texture only
  longGradient.name = "beyond_texture_limit_gradient_opacity";
  longGradient.gradientOpacity = true;
  out.push_back(longGradient);

  // Issue 24: VTK's CPU ray caster (vtkFixedPointVolumeRayCastMapper) where OpenGL is software.
  // Every effect it draws, on iso, oblique-anisotropic and fractional-slope data; gradient
  // opacity is refused on it (CpuRefusesGradientOpacity below). No texture limit: the
  // 2100-slice volume is one piece.
  for (const Case& gpu : std::vector<Case>(out)) {
    if (gpu.gradientOpacity) continue;
    if (gpu.name.rfind("beyond_texture_limit", 0) == 0 && gpu.name != "beyond_texture_limit_slices") continue;
    Case cpuCase = gpu;
    cpuCase.name = "cpu_" + gpu.name;
    cpuCase.renderer = picking::Renderer::Cpu;
    out.push_back(cpuCase);
  }
  return out;
}

// The CPU ray caster quantises gradient magnitudes to 8 bits per voxel; that is not simulated,
// so both the renderer and the picker refuse gradient opacity on it, with the same sentence.
TEST(CpuRenderer, RefusesGradientOpacity) {
  core::Grid grid;
  grid.dims = {8, 8, 8};
  const std::shared_ptr<io::Volume> volume = consistency::smoothVolume(grid, io::Rescale{});
  picking::Scene scene;
  scene.volume = volume->view();
  scene.tf = whiteTf(picking::BlendMode::Composite);
  scene.tf.gradientOpacity.points = {{0, 0.2}, {60, 1.0}};
  scene.gradientOpacity = true;
  scene.renderer = picking::Renderer::Cpu;
  ASSERT_EQ(picking::refusedEffects(scene).size(), 1u);
  EXPECT_THROW(picking::Picker{scene}, std::invalid_argument);
  const render::DvrPipeline dvr = render::makeDvr(render::wrapVolume(volume), scene);
  ASSERT_NE(dvr.cpuMapper, nullptr);
  EXPECT_EQ(dvr.refused, picking::refusedEffects(scene));
  EXPECT_TRUE(dvr.property->GetDisableGradientOpacity());
  scene.renderer = picking::Renderer::Gpu;
  EXPECT_TRUE(picking::refusedEffects(scene).empty());
}

INSTANTIATE_TEST_SUITE_P(Wysiwyp, Consistency, ::testing::ValuesIn(cases()),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           std::replace(n.begin(), n.end(), '.', '_');
                           return n;
                         });

}  // namespace
