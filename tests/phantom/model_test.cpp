// Phantom composition, ray profiles and the voxelizer against point evaluation and
// analytic volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "phantom/anatomy.h"

namespace phantom {
namespace {

constexpr double kPi = 3.14159265358979323846;

Phantom nestedSpheres() {
  Phantom p;
  p.backgroundValue = -1000;
  p.add(Sphere{{0, 0, 0}, 20}, 40, "outer");
  p.add(Sphere{{5, 0, 0}, 6}, 300, "inner");
  return p;
}

TEST(PhantomModel, LaterShapesOverrideEarlierOnes) {
  const Phantom p = nestedSpheres();
  EXPECT_EQ(p.valueAt({30, 0, 0}), -1000);
  EXPECT_EQ(p.valueAt({-10, 0, 0}), 40);
  EXPECT_EQ(p.valueAt({5, 0, 0}), 300);
  EXPECT_EQ(p.find("inner"), 1);
  EXPECT_EQ(p.find("missing"), -1);
}

TEST(PhantomModel, SpansListEveryShapeOnTheRay) {
  const auto spans = nestedSpheres().spans({{-50, 0, 0}, {1, 0, 0}});
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].name, "outer");
  EXPECT_NEAR(spans[0].spans[0].entryMm, 30, 1e-12);
  EXPECT_NEAR(spans[0].spans[0].exitMm, 70, 1e-12);
  EXPECT_EQ(spans[1].name, "inner");
  EXPECT_NEAR(spans[1].spans[0].entryMm, 49, 1e-12);
  EXPECT_NEAR(spans[1].spans[0].exitMm, 61, 1e-12);
}

TEST(PhantomModel, ProfileMatchesDenseSamplingOfDemoAnatomy) {
  const Phantom p = demoAnatomy();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const double lengthMm = 500, stepMm = 0.05;
  size_t segments = 0;
  for (int r = 0; r < 12; ++r) {
    const Vec3 dir = normalized(Vec3{u(rng), u(rng), 0.3 * u(rng)});
    const Ray ray{Vec3{0, 0, 100 * u(rng)} - 250.0 * dir, dir};
    const std::vector<Segment> profile = p.profile(ray, lengthMm);
    ASSERT_FALSE(profile.empty());
    EXPECT_EQ(profile.front().startMm, 0);
    EXPECT_EQ(profile.back().endMm, lengthMm);
    segments += profile.size();
    size_t s = 0;
    for (double t = 0.5 * stepMm; t < lengthMm; t += stepMm) {
      while (profile[s].endMm < t) ++s;
      if (t - profile[s].startMm < 1e-9 || profile[s].endMm - t < 1e-9) continue;
      ASSERT_EQ(p.valueAt(ray.originLps + t * dir), profile[s].value) << "ray " << r << " t=" << t;
    }
    for (size_t i = 1; i < profile.size(); ++i) {
      EXPECT_EQ(profile[i].startMm, profile[i - 1].endMm);
      EXPECT_NE(profile[i].value, profile[i - 1].value);
    }
  }
  EXPECT_GT(segments, 12u * 5);  // rays cross the anatomy, not just air
}

// An oblique, anisotropic grid so that rows are not aligned with any shape.
core::Grid obliqueGrid() {
  core::Grid g;
  g.dims = {61, 47, 23};
  g.spacingMm = {6.5, 7.25, 14};
  const Frame f = frameAlong({0, 0, 0}, {0.2, -0.3, 1});
  g.direction = f.axes;
  g.originLps = Vec3{0, 0, 0} - g.indexToLps(30, 23, 11);
  return g;
}

TEST(PhantomVoxelize, UnsupersampledVoxelEqualsValueAtItsCentre) {
  const Phantom p = demoAnatomy();
  const core::Grid g = obliqueGrid();
  VoxelizeOptions options;
  options.type = core::VoxelType::Float32;
  options.threads = 2;
  const Voxels v = voxelize(p, g, options);
  ASSERT_EQ(v.floatVoxels.size(), static_cast<size_t>(g.voxelCount()));
  int distinct = 0;
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const double truth = p.valueAt(g.indexToLps(i, j, k));
        if (truth != p.backgroundValue) ++distinct;
        ASSERT_EQ(v.at(i, j, k), truth) << i << " " << j << " " << k;
      }
  EXPECT_GT(distinct, 1000);
}

TEST(PhantomVoxelize, Int16RoundsAndClamps) {
  Phantom p;
  p.backgroundValue = -40000;
  p.add(Box{{-1, -1, -1}, {1, 1, 1}}, 12.6);
  core::Grid g;
  g.dims = {3, 1, 1};
  g.originLps = {-1, 0, 0};
  g.spacingMm = {1, 1, 1};
  p.add(Box{{0.5, -1, -1}, {2, 1, 1}}, 99999);
  const Voxels v = voxelize(p, g);
  EXPECT_EQ(v.int16Voxels, (std::vector<int16_t>{13, 13, 32767}));
  g.originLps = {-3, 0, 0};
  EXPECT_EQ(voxelize(p, g).int16Voxels, (std::vector<int16_t>{-32768, -32768, 13}));
}

TEST(PhantomVoxelize, SupersampledSphereKeepsItsVolume) {
  Phantom p;
  p.backgroundValue = 0;
  const double radius = 9.3;
  p.add(Sphere{{0.37, -0.21, 0.11}, radius}, 1000);
  core::Grid g;
  g.dims = {24, 24, 24};
  g.originLps = {-11.5, -11.5, -11.5};
  VoxelizeOptions options;
  options.type = core::VoxelType::Float32;
  options.supersample = 4;
  const Voxels v = voxelize(p, g, options);
  double volume = 0;
  int partial = 0;
  for (float f : v.floatVoxels) {
    volume += f / 1000.0;
    if (f > 0 && f < 1000) ++partial;
  }
  EXPECT_NEAR(volume, 4.0 / 3.0 * kPi * radius * radius * radius, 0.01 * 3370);
  EXPECT_GT(partial, 500);  // the edge is smoothed, not binary
  EXPECT_EQ(v.at(12, 12, 12), 1000);
  EXPECT_EQ(v.at(0, 0, 0), 0);
}

TEST(PhantomVoxelize, NoiseIsDeterministicAndHasTheRequestedSigma) {
  Phantom p;
  p.backgroundValue = 100;
  core::Grid g;
  g.dims = {64, 64, 16};
  VoxelizeOptions options;
  options.type = core::VoxelType::Float32;
  options.noiseSigma = 20;
  options.seed = 42;
  options.threads = 1;
  const Voxels a = voxelize(p, g, options);
  options.threads = 3;
  EXPECT_EQ(voxelize(p, g, options).floatVoxels, a.floatVoxels);
  options.seed = 43;
  EXPECT_NE(voxelize(p, g, options).floatVoxels, a.floatVoxels);

  double sum = 0, sum2 = 0;
  for (float f : a.floatVoxels) {
    sum += f - 100;
    sum2 += (f - 100) * (f - 100);
  }
  const double n = static_cast<double>(a.floatVoxels.size());
  EXPECT_NEAR(sum / n, 0, 0.5);
  EXPECT_NEAR(std::sqrt(sum2 / n), 20, 0.4);
}

TEST(PhantomVoxelize, RejectsInvalidGrids) {
  core::Grid g;
  g.dims = {0, 4, 4};
  EXPECT_THROW(voxelize(Phantom{}, g), std::invalid_argument);
  g.dims = {4, 4, 4};
  g.spacingMm = {1, -1, 1};
  EXPECT_THROW(voxelize(Phantom{}, g), std::invalid_argument);
  g.spacingMm = {1, 1, 1};
  VoxelizeOptions options;
  options.supersample = 0;
  EXPECT_THROW(voxelize(Phantom{}, g, options), std::invalid_argument);
}

TEST(PhantomAnatomy, DemoHasRealisticSizeAndValues) {
  const Phantom p = demoAnatomy();
  // Body outline: 350 mm wide, 250 mm deep, surrounded by air.
  const auto across = p.spans({{-300, 0, 0}, {1, 0, 0}});
  ASSERT_FALSE(across.empty());
  EXPECT_EQ(across[0].name, "subcutaneous fat");
  EXPECT_NEAR(across[0].spans[0].exitMm - across[0].spans[0].entryMm, 350, 1e-9);
  EXPECT_EQ(p.valueAt({0, -130, 0}), -1000);
  EXPECT_EQ(p.valueAt({0, -120, 0}), -100);
  EXPECT_EQ(p.valueAt({15, 15, 0}), 300);     // aorta
  EXPECT_EQ(p.valueAt({-65, -10, 45}), 60);   // liver
  EXPECT_EQ(p.valueAt({-80, -20, 40}), 20);   // liver lesion
  EXPECT_EQ(p.valueAt({-80, 10, 150}), -850); // right lung
  EXPECT_EQ(p.valueAt({0, 50, -160}), 250);   // cancellous bone of a vertebra

  const core::Grid g = demoGrid();
  const Vec3 far = g.indexToLps(g.dims[0] - 1, g.dims[1] - 1, g.dims[2] - 1);
  EXPECT_EQ(far.x, 191.25);
  EXPECT_EQ(far.z, 159);
}

}  // namespace
}  // namespace phantom
