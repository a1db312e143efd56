// Growing from a seed and from a WYSIWYP pick on analytic phantoms with smooth edges and
// noise, oblique and anisotropic grids: volume, Dice, what of a touching structure or a
// same-valued neighbour is taken; the edits and the quantities.
#include <gtest/gtest.h>

#include <cmath>

#include "picking/pick.h"
#include "picking/transfer_function.h"
#include "segment/edit.h"
#include "segment/grow.h"
#include "segment/measure.h"
#include "segment/mesh.h"
#include "tests/segment/segment_fixture.h"

using namespace segtest;

namespace {

// The point-spread of the simulated scanner: edges ramp over about 2 mm.
constexpr double kPsfMm = 0.7;

struct Case {
  const char* name;
  core::Vec3 spacing;
  double rotationDeg;
};

class GrowOnPhantoms : public ::testing::TestWithParam<Case> {
 protected:
  phantom::Voxels voxels(const phantom::Phantom& p) {
    return scannerLike(p, obliqueGrid({8, 0, 0}, 26, GetParam().spacing, GetParam().rotationDeg), kPsfMm, 20);
  }
};

TEST_P(GrowOnPhantoms, SphereTouchingBoneTakesNoBone) {
  const phantom::Phantom p = sphereTouchingBone();
  const phantom::Voxels v = voxels(p);
  const segment::GrowResult r = segment::grow(view(v), {-2, 1, 0.5});
  const Agreement a = agreement(r.labels, p, "vessel");
  const double volume = double(r.voxels) * segment::voxelVolumeMm3(v.grid);
  const double truth = sphereVolumeMm3(kSphereRadius);
  RecordProperty("dice", std::to_string(a.dice));
  std::printf("%s bone: range [%.1f, %.1f] r %.2f voxels %lld volume %.1f (truth %.1f) dice %.4f taken %lld\n",
              GetParam().name, r.estimate.range.lo, r.estimate.range.hi, r.openingRadiusMm, (long long)r.voxels,
              volume, truth, a.dice, (long long)a.takenFromOthers);
  EXPECT_NEAR(volume, truth, 0.03 * truth);
  EXPECT_GE(a.dice, 0.93);
  EXPECT_LT(double(a.takenFromOthers), 0.005 * double(a.truthVoxels));
}

TEST_P(GrowOnPhantoms, NeckToSameValuedNeighbourIsNotBridged) {
  const phantom::Phantom p = sphereWithNeck();
  const phantom::Voxels v = voxels(p);
  const segment::GrowResult r = segment::grow(view(v), {1, -2, 0});
  const Agreement a = agreement(r.labels, p, "vessel");
  const double volume = double(r.voxels) * segment::voxelVolumeMm3(v.grid);
  const double truth = sphereVolumeMm3(kSphereRadius);
  std::printf("%s neck: range [%.1f, %.1f] r %.2f voxels %lld volume %.1f (truth %.1f) dice %.4f taken %lld\n",
              GetParam().name, r.estimate.range.lo, r.estimate.range.hi, r.openingRadiusMm, (long long)r.voxels,
              volume, truth, a.dice, (long long)a.takenFromOthers);
  EXPECT_NEAR(volume, truth, 0.03 * truth);
  EXPECT_GE(a.dice, 0.93);
  EXPECT_LT(double(a.takenFromOthers), 0.005 * double(a.truthVoxels));
}

TEST_P(GrowOnPhantoms, FromAPickThroughTheSphere) {
  const phantom::Phantom p = sphereTouchingBone();
  const phantom::Voxels v = voxels(p);
  picking::Scene scene;
  scene.volume = view(v);
  scene.tf = picking::preset("ct-angio");
  scene.sampleDistanceMm = 0.5;
  // From anterior-left, through the sphere's centre, away from the bone.
  const picking::Ray ray{{-5, -60, 2}, {0.05, 1, -0.02}};
  picking::PickOptions options;
  options.position = picking::Position::Centre;
  const picking::PickResult pick = picking::Picker(scene).pick(ray, options);
  ASSERT_TRUE(pick.hit);
  const segment::GrowResult r = segment::growFromPick(scene, ray, pick);
  const Agreement a = agreement(r.labels, p, "vessel");
  std::printf("%s pick: plateau %.1f sigma %.1f range [%.1f, %.1f] dice %.4f\n", GetParam().name,
              r.estimate.plateau, r.estimate.noiseSigma, r.estimate.range.lo, r.estimate.range.hi, a.dice);
  EXPECT_NEAR(r.estimate.plateau, 300, 15);
  EXPECT_GE(a.dice, 0.93);
  EXPECT_LT(double(a.takenFromOthers), 0.005 * double(a.truthVoxels));
}

INSTANTIATE_TEST_SUITE_P(Grids, GrowOnPhantoms,
                         ::testing::Values(Case{"axial_iso", {0.7, 0.7, 0.7}, 0},
                                           Case{"oblique_aniso", {0.6, 0.6, 1.5}, 23},
                                           Case{"oblique_thick", {0.8, 0.7, 2.0}, 41}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Grow, RefusesASeedOutsideTheVolume) {
  const phantom::Voxels v = phantom::voxelize(sphereTouchingBone(), obliqueGrid({0, 0, 0}, 15, {1, 1, 1}, 10));
  EXPECT_THROW(segment::grow(view(v), {200, 0, 0}), std::invalid_argument);
}

TEST(Mesh, ClosedAndEnclosesTheLabelsVolume) {
  const phantom::Phantom p = sphereTouchingBone();
  for (double deg : {0.0, 31.0}) {
    const phantom::Voxels v = phantom::voxelize(p, obliqueGrid({0.3, -0.2, 0.1}, 14, {0.6, 0.7, 1.4}, deg), {});
    segment::LabelMap map(v.grid);
    for (size_t n = 0; n < map.voxels.size(); ++n) map.voxels[n] = v.int16Voxels[n] == 300;
    const segment::Mesh mesh = segment::labelSurface(map, 1);
    EXPECT_EQ(segment::openOrInconsistentEdges(mesh), 0);
    const double labelVolume = double(segment::countLabel(map, 1)) * segment::voxelVolumeMm3(v.grid);
    const double meshVolume = segment::enclosedVolumeMm3(mesh);
    std::printf("mesh %.0f deg: %zu triangles, label %.1f mm3, mesh %.1f mm3, area %.1f (sphere %.1f)\n", deg,
                mesh.triangles.size(), labelVolume, meshVolume, segment::surfaceAreaMm2(mesh),
                4 * M_PI * kSphereRadius * kSphereRadius);
    EXPECT_NEAR(meshVolume, labelVolume, 0.03 * labelVolume);
    EXPECT_NEAR(segment::maxDiameterMm(mesh), 2 * kSphereRadius, 1.4);  // a voxel step
  }
}

// The largest diameter of a large mesh (past the exhaustive 3000 vertices) against every
// pair of its vertices: never longer, and within the 0.1 % the 1000 directions promise, for a
// round cloud, a long thin one and a lattice whose ties are many.
TEST(Mesh, LargestDiameterOfManyVerticesMatchesEveryPair) {
  std::vector<std::vector<core::Vec3>> clouds(3);
  uint32_t state = 12345;
  auto uniform = [&state] { return (state = state * 1664525u + 1013904223u) / 4294967296.0; };
  for (int i = 0; i < 6000; ++i) {
    const double z = 2 * uniform() - 1, a = 2 * M_PI * uniform(), r = std::sqrt(1 - z * z);
    const double radius = 20 + 0.5 * uniform();
    clouds[0].push_back({radius * r * std::cos(a) + 3, radius * r * std::sin(a) - 7, radius * z});
    clouds[1].push_back({150 * uniform(), 4 * uniform() + 0.01 * i, 3 * uniform()});
  }
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 20; ++y)
      for (int z = 0; z < 12; ++z) clouds[2].push_back({0.7 * x, 0.7 * y, 1.5 * z});
  for (const auto& cloud : clouds) {
    segment::Mesh mesh;
    mesh.verticesLps = cloud;
    double exact = 0;
    for (size_t a = 0; a < cloud.size(); ++a)
      for (size_t b = a + 1; b < cloud.size(); ++b) exact = std::max(exact, core::norm(cloud[a] - cloud[b]));
    const double found = segment::maxDiameterMm(mesh);
    EXPECT_LE(found, exact + 1e-12);
    EXPECT_GE(found, exact * (1 - 1e-3)) << cloud.size() << " vertices";
  }
}

TEST(Edit, GrowShrinkSmoothIslandsBrush) {
  core::Grid g;
  g.dims = {60, 60, 30};
  g.spacingMm = {0.5, 0.5, 1.0};
  g.originLps = {-15, -15, -15};
  segment::LabelMap map(g);
  EXPECT_GT(segment::paintSphere(map, {0, 0, 0}, 8, 1), 0);
  const int64_t before = segment::countLabel(map, 1);
  const double voxelMm3 = segment::voxelVolumeMm3(g);
  EXPECT_NEAR(double(before) * voxelMm3, sphereVolumeMm3(8), 0.03 * sphereVolumeMm3(8));
  segment::dilate(map, 1, 2);
  segment::LabelMap ten(g);
  segment::paintSphere(ten, {0, 0, 0}, 10, 1);
  // Within 2 mm of the 8 mm ball's voxel centres: the 10 mm ball less up to half a voxel.
  EXPECT_NEAR(double(segment::countLabel(map, 1)), double(segment::countLabel(ten, 1)), 0.08 * double(segment::countLabel(ten, 1)));
  segment::erode(map, 1, 2);
  EXPECT_NEAR(double(segment::countLabel(map, 1)), double(before), 0.03 * double(before));
  segment::paintSphere(map, {11, 11, 0}, 2, 1);  // an island
  const int64_t withIsland = segment::countLabel(map, 1);
  EXPECT_GT(segment::keepLargestIsland(map, 1), 0);
  EXPECT_LT(segment::countLabel(map, 1), withIsland);
  const int64_t beforeSmooth = segment::countLabel(map, 1);
  segment::smooth(map, 1, 1.0);
  EXPECT_NEAR(double(segment::countLabel(map, 1)), double(beforeSmooth), 0.05 * double(beforeSmooth));
  EXPECT_GT(segment::eraseSphere(map, {0, 0, 0}, 3, 1), 0);
  EXPECT_EQ(map.voxels[size_t(map.index(30, 30, 15))], 0);
}

TEST(Measure, QuantitiesOfAUniformSphere) {
  core::Grid g;
  g.dims = {50, 50, 50};
  g.spacingMm = {0.5, 0.5, 0.5};
  g.originLps = {-12.25, -12.25, -12.25};
  segment::LabelMap map(g);
  segment::paintSphere(map, {0, 0, 0}, 10, 2);
  std::vector<int16_t> values(size_t(g.voxelCount()), 100);
  const core::VolumeView v{values.data(), core::VoxelType::Int16, core::Rescale{1, -50}, g};
  const segment::Quantities q = segment::measure(map, 2, v);
  EXPECT_NEAR(q.volumeMl, sphereVolumeMm3(10) / 1000, 0.02 * sphereVolumeMm3(10) / 1000);
  EXPECT_NEAR(q.meshVolumeMl, q.volumeMl, 0.03 * q.volumeMl);
  EXPECT_NEAR(q.surfaceMm2, 4 * M_PI * 100, 0.12 * 4 * M_PI * 100);  // a binary label's steps: +10 %
  EXPECT_DOUBLE_EQ(q.mean, 50);
  EXPECT_DOUBLE_EQ(q.sd, 0);
  EXPECT_DOUBLE_EQ(q.min, 50);
  EXPECT_DOUBLE_EQ(q.max, 50);
  EXPECT_NEAR(q.maxDiameterMm, 20, 1.0);
}

}  // namespace

namespace {
// Without the opening, the same range leaks: along the bone's partial-volume shell and
// through the neck. This is what the opening buys.
TEST(Grow, WithoutTheOpeningTheRangeAloneLeaks) {
  for (const auto& [phantomCase, target] :
       {std::pair{sphereTouchingBone(), "vessel"}, std::pair{sphereWithNeck(), "vessel"}}) {
    const phantom::Voxels v = scannerLike(phantomCase, obliqueGrid({8, 0, 0}, 26, {0.6, 0.6, 1.5}, 23), kPsfMm, 20);
    segment::GrowOptions options;
    options.openingRadiusMm = 0;
    const segment::GrowResult r = segment::grow(view(v), {-2, 1, 0.5}, options);
    const Agreement a = agreement(r.labels, phantomCase, target);
    std::printf("no opening: voxels %lld, taken from others %lld (%.1f %% of the target)\n", (long long)r.voxels,
                (long long)a.takenFromOthers, 100.0 * double(a.takenFromOthers) / double(a.truthVoxels));
    EXPECT_GT(double(a.takenFromOthers), 0.005 * double(a.truthVoxels));
  }
}
}  // namespace

// The cancel flag (a grow off the GUI thread): set, the grow stops with Cancelled; clear, the
// same voxels as a grow without it.
TEST(Grow, StopsWhenCancelledAndACleanFlagChangesNothing) {
  const phantom::Phantom p = sphereTouchingBone();
  const phantom::Voxels v = scannerLike(p, obliqueGrid({8, 0, 0}, 26, {0.5, 0.5, 0.5}, 0), kPsfMm, 20);
  const segment::GrowResult plain = segment::grow(view(v), {-2, 1, 0.5});
  ASSERT_GT(plain.voxels, 0);
  std::atomic<bool> cancel{false};
  segment::GrowOptions options;
  options.cancel = &cancel;
  const segment::GrowResult flagged = segment::grow(view(v), {-2, 1, 0.5}, options);
  EXPECT_EQ(flagged.voxels, plain.voxels);
  EXPECT_TRUE(flagged.labels.voxels == plain.labels.voxels);
  cancel = true;
  EXPECT_THROW(segment::grow(view(v), {-2, 1, 0.5}, options), segment::Cancelled);
}
