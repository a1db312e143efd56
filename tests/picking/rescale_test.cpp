// Issue 13: a volume kept as stored integers plus one rescale must pick exactly as the same
// values held as floats. The float reference is computed here, voxel by voxel, from the stored
// integers and the slope/intercept; the picker classifies the int16 volume in voxel units
// (its opacity table over the TF mapped through the rescale), so this checks that mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "picking/benchmark_rays.h"
#include "picking/pick.h"

namespace {

constexpr int kN = 40;
constexpr double kSlope = 2.36, kIntercept = -1024;

// Stored integers of a smooth blob field: air around tissue around a dense core.
std::vector<int16_t> storedField() {
  std::vector<int16_t> out;
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const double r = std::sqrt(std::pow(i - 19.5, 2) + std::pow(j - 17.0, 2) + std::pow(k - 21.0, 2));
        const double hu = -1000 + 1050 / (1 + std::exp((r - 13) / 1.5)) + 900 / (1 + std::exp((r - 6) / 1.2));
        out.push_back(int16_t(std::lround((hu - kIntercept) / kSlope)));
      }
  return out;
}

picking::Scene sceneOf(const void* voxels, picking::VoxelType type, picking::Rescale rescale) {
  picking::Scene s;
  s.volume.voxels = voxels;
  s.volume.type = type;
  s.volume.rescale = rescale;
  s.volume.grid.dims = {kN, kN, kN};
  s.volume.grid.spacingMm = {0.8, 0.8, 1.1};
  s.volume.grid.originLps = {-10, 5, 30};
  s.tf.scalarOpacity.points = {{-700, 0}, {-100, 0.05}, {150, 0.25}, {600, 0.9}};
  s.tf.gradientOpacity.points = {{0, 0.3}, {90, 1}};
  s.sampleDistanceMm = 0.5;
  return s;
}

struct Pair {
  std::vector<int16_t> stored = storedField();
  std::vector<float> values;
  Pair() {
    for (int16_t v : stored) values.push_back(float(v * kSlope + kIntercept));
  }
};

void comparePicks(bool gradientOpacity) {
  const Pair p;
  picking::Scene ints = sceneOf(p.stored.data(), picking::VoxelType::Int16, {kSlope, kIntercept});
  picking::Scene floats = sceneOf(p.values.data(), picking::VoxelType::Float32, {});
  ints.gradientOpacity = floats.gradientOpacity = gradientOpacity;
  const picking::Picker a(ints), b(floats);
  const auto rays = picking::randomRaysThroughVolume(floats.volume, 300, picking::RayDirections::Oblique, 13);
  int hits = 0, sameCentre = 0, sameMax = 0;
  double worstOpacity = 0, worstValue = 0;
  for (const picking::Ray& ray : rays) {
    const picking::PickResult x = a.pick(ray), y = b.pick(ray);
    ASSERT_EQ(x.samples, y.samples);
    worstOpacity = std::max(worstOpacity, std::abs(x.finalOpacity - y.finalOpacity));
    if (x.hit && y.hit) {
      ++hits;
      sameCentre += std::abs(x.sCentre - y.sCentre) <= ints.sampleDistanceMm;
    }
    picking::PickOptions maxValue;
    maxValue.method = picking::Method::MaxValue;
    const picking::PickResult mx = a.pick(ray, maxValue), my = b.pick(ray, maxValue);
    worstValue = std::max(worstValue, std::abs(mx.maxValue - my.maxValue) / std::max(1.0, std::abs(my.maxValue)));
    sameMax += mx.sMaxValue == my.sMaxValue;
  }
  EXPECT_GT(hits, 200) << "the rays must see the blob";
  EXPECT_GE(sameCentre, hits * 99 / 100);
  EXPECT_LE(worstOpacity, 2e-3);
  EXPECT_LE(worstValue, 1e-6) << "pick values must be the rescaled values";
  EXPECT_GE(sameMax, 297);
}

TEST(RescaledVolume, PicksAsTheSameValuesInFloat) { comparePicks(false); }
TEST(RescaledVolume, PicksAsTheSameValuesInFloatWithGradientOpacity) { comparePicks(true); }

}  // namespace
