// render::PlaneReslice (vtkImageReslice) against the tests' own trilinear sampling of the
// voxels, on phantoms written as real DICOM and loaded through io/: thin oblique planes
// (p99 error <= 1% of the value range) and MIP / MinIP / mean slabs against sampling along
// the normal every 0.1 voxel (p99 <= 2%).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>

#include "render/plane_reslice.h"
#include "tests/render/reslice_phantoms.h"
#include "tests/render/trilinear_reference.h"

namespace {

using render::SlabMode;
using render::Vec3;
using rendertest::GridKind;

struct Loaded {
  std::shared_ptr<io::Volume> volume;
  rendertest::TrilinearField truth;
  double range = 1;
};

// Each phantom is written and loaded once per test program.
const Loaded& loaded(GridKind kind) {
  static std::map<GridKind, Loaded> cache;
  auto it = cache.find(kind);
  if (it == cache.end()) {
    Loaded l;
    l.volume = rendertest::writeAndLoadPhantom(kind, std::string("reslice-") + rendertest::gridName(kind)).volume;
    l.truth = rendertest::fieldOf(*l.volume);
    l.range = l.truth.maxValue() - l.truth.minValue();
    it = cache.emplace(kind, std::move(l)).first;
  }
  return it->second;
}

double smallestSpacing(const io::Volume& v) {
  return std::min({v.grid.spacingMm.x, v.grid.spacingMm.y, v.grid.spacingMm.z});
}

struct Comparison {
  std::vector<double> errors;
  double minCompared = 1e300, maxCompared = -1e300;
};

// Compares the image with `truthAt(lps)` wherever the truth has a value.
template <class Truth>
Comparison compare(const render::SlicePlane& plane, const render::SliceImage& image, Truth truthAt) {
  Comparison c;
  for (int row = 0; row < image.height; ++row)
    for (int col = 0; col < image.width; ++col) {
      const std::optional<double> truth = truthAt(plane.pixelToLps(col, row));
      if (!truth) continue;
      c.errors.push_back(std::abs(image.at(col, row) - *truth));
      c.minCompared = std::min(c.minCompared, *truth);
      c.maxCompared = std::max(c.maxCompared, *truth);
    }
  return c;
}

struct PlaneCase {
  GridKind grid;
  Vec3 point, normal;
  std::optional<Vec3> up;
  double pixelMm;
};

void PrintTo(const PlaneCase& c, std::ostream* os) {
  *os << rendertest::gridName(c.grid) << " normal (" << c.normal.x << ", " << c.normal.y << ", " << c.normal.z << ")";
}

class ThinPlane : public ::testing::TestWithParam<PlaneCase> {};

TEST_P(ThinPlane, MatchesTrilinearSamplingOfTheVoxels) {
  const PlaneCase& c = GetParam();
  const Loaded& l = loaded(c.grid);
  const render::SlicePlane plane = render::makeSlicePlane(c.point, c.normal, c.up, 160, 140, c.pixelMm);
  render::PlaneReslice reslice;
  reslice.setVolume(render::wrapVolume(l.volume));
  reslice.setPlane(plane);
  const render::SliceImage image = reslice.image();
  ASSERT_EQ(image.values.size(), size_t{160 * 140});
  const Comparison cmp = compare(plane, image, [&](const Vec3& lps) { return l.truth.at(lps); });
  // The plane crosses the body: a good part of the image is compared, over most of the range.
  ASSERT_GT(cmp.errors.size(), size_t{160 * 140 / 4});
  EXPECT_GT(cmp.maxCompared - cmp.minCompared, 0.5 * l.range);
  EXPECT_LE(rendertest::quantile(cmp.errors, 0.99), 0.01 * l.range);
  // Outside the volume: the data's minimum.
  const std::optional<double> corner = l.truth.at(plane.pixelToLps(0, 0));
  if (!corner) {
    EXPECT_FLOAT_EQ(image.at(0, 0), static_cast<float>(l.truth.minValue()));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Phantoms, ThinPlane,
    ::testing::Values(PlaneCase{GridKind::Oblique, {2, -3, 1}, {0.3, -0.5, 0.8}, std::nullopt, 0.6},
                      PlaneCase{GridKind::Oblique, {-4, 5, 3}, {0.9, 0.2, -0.4}, Vec3{0.1, 0.3, 1}, 0.45},
                      PlaneCase{GridKind::Anisotropic, {1, 2, -2}, {1, 1, 0.2}, std::nullopt, 0.5},
                      PlaneCase{GridKind::Anisotropic, {0, 0, 5}, {0, 0, 1}, std::nullopt, 0.5},
                      PlaneCase{GridKind::Tilted, {3, 1, -4}, {0.2, 0.9, 0.3}, Vec3{0, 0, 1}, 0.5},
                      PlaneCase{GridKind::Tilted, {0, 4, 2}, {0.1, -0.3, 0.95}, std::nullopt, 0.55}),
    [](const auto& info) { return std::string(rendertest::gridName(info.param.grid)) + std::to_string(info.index); });

struct SlabCase {
  GridKind grid;
  SlabMode mode;
  double thicknessMm;
};

const char* modeName(SlabMode mode) {
  switch (mode) {
    case SlabMode::Mip:
      return "mip";
    case SlabMode::MinIp:
      return "minip";
    case SlabMode::Mean:
      return "mean";
  }
  return "";
}

void PrintTo(const SlabCase& c, std::ostream* os) {
  *os << rendertest::gridName(c.grid) << " " << modeName(c.mode) << " " << c.thicknessMm << " mm";
}

class SlabImage : public ::testing::TestWithParam<SlabCase> {};

TEST_P(SlabImage, MatchesFineSamplingAlongTheNormal) {
  const SlabCase& c = GetParam();
  const Loaded& l = loaded(c.grid);
  const render::SlicePlane plane = render::makeSlicePlane({1, -2, 2}, {0.35, -0.45, 0.82}, std::nullopt, 100, 90, 0.7);
  render::PlaneReslice reslice;
  reslice.setVolume(render::wrapVolume(l.volume));
  reslice.setPlane(plane, {c.thicknessMm, c.mode});
  const render::SliceImage slab = reslice.image();
  const Comparison cmp = compare(plane, slab, [&](const Vec3& lps) {
    return rendertest::slabAlongNormal(l.truth, lps, plane.normalLps, c.thicknessMm, 0.1 * smallestSpacing(*l.volume), c.mode);
  });
  ASSERT_GT(cmp.errors.size(), size_t{100 * 90 / 4});
  EXPECT_LE(rendertest::quantile(cmp.errors, 0.99), 0.02 * l.range);
  // A slab is not the thin plane: somewhere it differs by more than the tolerance.
  reslice.setPlane(plane);
  const render::SliceImage thin = reslice.image();
  double largest = 0;
  for (size_t i = 0; i < thin.values.size(); ++i) largest = std::max<double>(largest, std::abs(thin.values[i] - slab.values[i]));
  EXPECT_GT(largest, 0.1 * l.range);
}

INSTANTIATE_TEST_SUITE_P(
    Phantoms, SlabImage,
    ::testing::Values(SlabCase{GridKind::Oblique, SlabMode::Mip, 8}, SlabCase{GridKind::Oblique, SlabMode::MinIp, 6},
                      SlabCase{GridKind::Oblique, SlabMode::Mean, 10}, SlabCase{GridKind::Anisotropic, SlabMode::Mip, 12},
                      SlabCase{GridKind::Tilted, SlabMode::Mean, 7}, SlabCase{GridKind::Tilted, SlabMode::MinIp, 9}),
    [](const auto& info) {
      return std::string(rendertest::gridName(info.param.grid)) + "_" + modeName(info.param.mode) +
             std::to_string(info.index);
    });

TEST(SlabSampling, SamplesAreAtMostTheStepApartAndReachBothFaces) {
  EXPECT_EQ(render::slabSampleCount(0, 0.5), 1);
  EXPECT_EQ(render::slabSampleCount(20, 0.5), 41);  // 0.5 mm apart exactly
  EXPECT_EQ(render::slabSampleCount(20.1, 0.5), 42);
  for (double t : {0.3, 1.0, 7.7, 33.0}) EXPECT_LE(t / (render::slabSampleCount(t, 0.4) - 1), 0.4 + 1e-12);
}

TEST(PlaneReslice, RefusesANegativeSlab) {
  render::PlaneReslice reslice;
  EXPECT_THROW(reslice.setPlane(render::SlicePlane{}, {-1, SlabMode::Mip}), std::invalid_argument);
}

}  // namespace
