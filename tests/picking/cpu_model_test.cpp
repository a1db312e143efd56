// The CPU ray caster's sampling as the picker simulates it (Scene::renderer = Cpu; issue 24,
// docs/picking.md "Two renderers"), against values worked out by hand from its rules. The
// pixel-by-pixel check against VTK itself is tests/render/consistency_test.cpp (cpu_*).
#include <gtest/gtest.h>

#include <cmath>

#include "picking/compositing.h"
#include "tests/picking/picking_fixture.h"

using namespace picking;
using picking_test::cubeGrid;
using picking_test::sceneOf;

namespace {

phantom::Voxels uniformCube(int n, double value) {
  phantom::Phantom p;
  p.backgroundValue = value;
  return picking_test::voxelize(p, cubeGrid(n, 1.0));
}

TransferFunction flatTf(double alpha) {
  TransferFunction tf;
  tf.name = "flat";
  tf.scalarOpacity.points = {{-2000, alpha}, {4000, alpha}};
  return tf;
}

}  // namespace

TEST(CpuModel, FixedPointCompositingRoundsAndStopsAsVtk) {
  std::vector<double> a;
  EXPECT_EQ(compositeFixedPoint({}, a), 0.0);
  // One opaque sample: everything remains white.
  EXPECT_DOUBLE_EQ(compositeFixedPoint({0x7fff}, a), 1.0);
  // rem 32767 -> (32767 * 16384 + 32767) >> 15 = 16384; white (16384 * 32767 + 32767) >> 15.
  std::vector<double> contribution;
  const double half = compositeFixedPoint({16384, 0, 16384}, a, &contribution);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_DOUBLE_EQ(a[0], 16384 / 32767.0);
  EXPECT_DOUBLE_EQ(a[1], a[0]);             // a zero entry composites nothing
  EXPECT_EQ(contribution[1], 0.0);
  EXPECT_DOUBLE_EQ(half, (16384 + 8192) / 32767.0);
  // Early termination: once fewer than 0xff of 0x7fff remain, later samples add nothing.
  std::vector<unsigned short> dense(40, 8000);
  compositeFixedPoint(dense, a);
  int changes = 0;
  for (size_t k = 1; k < a.size(); ++k) changes += a[k] != a[k - 1];
  EXPECT_LT(changes, 39);
  EXPECT_LT(a.back(), 1.0);
  EXPECT_GT(a.back(), 1.0 - 300 / 32767.0);
}

// The grid starts at the near plane (Ray::gridAnchorS); the first sample is the first grid
// point after the entry into the box shrunk by 0.01 voxel. The GPU ray caster's starts one
// step after the box entry instead.
TEST(CpuModel, SampleGridIsAnchoredAtTheNearPlane) {
  const phantom::Voxels v = uniformCube(11, 100);  // index 0 at x = -5 mm
  Scene scene = sceneOf(v, flatTf(0.2), 0.5);
  PickOptions o;
  o.method = Method::FirstHit;  // places the first sample
  Ray ray{{-10, 0.2, 0.3}, {1, 0, 0}};
  ray.gridAnchorS = 0.3;  // entry at s = 5.01: 1 + int(4.71 / 0.5) = 10 steps -> 5.3
  const PickResult gpu = Picker(scene).pick(ray, o);
  ASSERT_TRUE(gpu.hit);
  EXPECT_NEAR(gpu.s, 5.5, 1e-9);
  EXPECT_EQ(gpu.samples, 20);  // 5.5 .. 15.0
  scene.renderer = Renderer::Cpu;
  const PickResult cpu = Picker(scene).pick(ray, o);
  ASSERT_TRUE(cpu.hit);
  EXPECT_NEAR(cpu.s, 5.3, 1e-9);
  EXPECT_NEAR(cpu.sEnter, 5.01, 1e-9);
  EXPECT_NEAR(cpu.sExit, 14.99, 1e-9);
  EXPECT_EQ(cpu.samples, 20);  // 5.3 .. 14.8: the last grid point before the exit
}

// Uniform data, flat TF: every sample's 15-bit table entry is round(a' * 32767) with
// a' = 1 - (1 - a)^(h/u), composited in 15 bits; the result within a few 1/32767 of the exact.
TEST(CpuModel, UniformVolumeCompositesItsTableEntry) {
  const phantom::Voxels v = uniformCube(21, 100);
  Scene scene = sceneOf(v, flatTf(0.05), 0.5);
  scene.renderer = Renderer::Cpu;
  const Ray ray{{-30, 0.1, 0.2}, {1, 0, 0}};
  const PickResult r = Picker(scene).pick(ray);
  ASSERT_GT(r.samples, 30);
  const double corrected = 1 - std::pow(1 - 0.05, 0.5);
  const double exact = 1 - std::pow(1 - std::round(corrected * 32767) / 32767, r.samples);
  EXPECT_NEAR(r.finalOpacity, exact, r.samples * 2.0 / 32767);
  // The GPU model of the same scene composites in double: close, not equal.
  scene.renderer = Renderer::Gpu;
  EXPECT_NEAR(Picker(scene).pick(ray).finalOpacity, r.finalOpacity, 0.02);
}

TEST(CpuModel, GradientOpacityIsRefused) {
  const phantom::Voxels v = uniformCube(8, 100);
  Scene scene = sceneOf(v, flatTf(0.1));
  scene.tf.gradientOpacity.points = {{0, 0.0}, {100, 1.0}};
  scene.gradientOpacity = true;
  EXPECT_NO_THROW(Picker{scene});
  scene.renderer = Renderer::Cpu;
  EXPECT_THROW(Picker{scene}, std::invalid_argument);
  scene.gradientOpacity = false;  // the TF may keep its points while the scene has it off
  EXPECT_NO_THROW(Picker{scene});
}
