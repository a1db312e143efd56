// Properties over thousands of random rays, volumes and transfer functions, and the
// convergence of the pick as the step shrinks, against an exactly interpolable volume.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/picking/picking_fixture.h"

using namespace picking;
using core::normalized;  // called with braced vectors, which argument-dependent lookup cannot see

namespace {

constexpr Method kAllMethods[] = {Method::Wysiwyp,  Method::FirstHit, Method::Threshold,
                                  Method::Isovalue, Method::MaxValue, Method::MaxContribution};

struct RandomCase {
  phantom::Voxels voxels;
  TransferFunction tf;
  double stepMm;
};

RandomCase randomCase(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  core::Grid g;
  g.dims = {24 + int(u(rng) * 12), 24 + int(u(rng) * 12), 10 + int(u(rng) * 20)};
  g.spacingMm = {0.5 + u(rng), 0.5 + u(rng), 0.5 + 3 * u(rng)};
  g.direction = picking_test::rotation({u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}, 90 * u(rng));
  g.originLps = {-20 * u(rng), -20 * u(rng), -20 * u(rng)};
  phantom::Phantom p;
  p.backgroundValue = -100 + 200 * u(rng);
  const Vec3 centre = g.indexToLps(0.5 * g.dims[0], 0.5 * g.dims[1], 0.5 * g.dims[2]);
  for (int i = 0; i < 4; ++i) {
    const Vec3 c = centre + Vec3{20 * (u(rng) - 0.5), 20 * (u(rng) - 0.5), 20 * (u(rng) - 0.5)};
    p.add(phantom::Sphere{c, 2 + 8 * u(rng)}, 1500 * u(rng));
  }
  phantom::VoxelizeOptions o;
  o.supersample = 1;
  o.noiseSigma = 20 * u(rng);
  o.seed = rng();
  o.threads = 1;
  RandomCase rc{phantom::voxelize(p, g, o), {}, 0.2 + 1.3 * u(rng)};
  double x = -150;
  for (int i = 0, n = 2 + int(u(rng) * 4); i < n; ++i) {
    x += 10 + 500 * u(rng);
    rc.tf.scalarOpacity.points.push_back({x, u(rng) < 0.3 ? 0.0 : (u(rng) < 0.2 ? 1.0 : u(rng))});
  }
  rc.tf.opacityUnitDistanceMm = 0.5 + 2 * u(rng);
  return rc;
}

bool same(const PickResult& a, const PickResult& b) {
  return a.hit == b.hit && a.reason == b.reason && a.s == b.s && a.sFront == b.sFront && a.sBack == b.sBack &&
         a.jump == b.jump && a.runnerUpJump == b.runnerUpJump && a.finalOpacity == b.finalOpacity;
}

}  // namespace

TEST(Properties, RandomRaysGiveFiniteDeterministicResultsInsideTheSegment) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0, rays = 0;
  for (int c = 0; c < 8; ++c) {
    const RandomCase rc = randomCase(rng);
    const Picker picker(picking_test::sceneOf(rc.voxels, rc.tf, rc.stepMm));
    const Vec3 centre = rc.voxels.grid.indexToLps(0.5 * rc.voxels.grid.dims[0], 0.5 * rc.voxels.grid.dims[1],
                                                0.5 * rc.voxels.grid.dims[2]);
    for (int i = 0; i < 250; ++i, ++rays) {
      const Vec3 d = normalized({u(rng), u(rng), u(rng)});
      const Ray ray{centre + Vec3{15 * u(rng), 15 * u(rng), 15 * u(rng)} - 80.0 * d, d};
      for (Method m : kAllMethods) {
        PickOptions o;
        o.method = m;
        o.wantProfile = m == Method::Wysiwyp;
        const PickResult r = picker.pick(ray, o);
        ASSERT_TRUE(same(r, picker.pick(ray, o))) << "not deterministic, case " << c << " ray " << i;
        ASSERT_TRUE(std::isfinite(r.finalOpacity));
        ASSERT_GE(r.finalOpacity, 0.0);
        ASSERT_LE(r.finalOpacity, 1.0);
        if (!r.hit) continue;
        hits += m == Method::Wysiwyp;
        for (double s : {r.s, r.positionLps.x, r.positionLps.y, r.positionLps.z}) ASSERT_TRUE(std::isfinite(s));
        ASSERT_GE(r.s, r.sEnter - 1e-9);
        ASSERT_LE(r.s, r.sExit + 1e-9);
        if (m != Method::Wysiwyp) continue;
        ASSERT_LE(r.sEnter, r.sFront);
        ASSERT_LE(r.sFront, r.sCentre);
        ASSERT_LE(r.sCentre, r.sBack);
        ASSERT_LE(r.sBack, r.sExit);
        ASSERT_GT(r.jump, 0.0);
        ASSERT_LE(r.jump, r.finalOpacity + 1e-12);
        ASSERT_GE(r.runnerUpJump, 0.0);
        ASSERT_LE(r.runnerUpJump, r.jump * (1 + 1e-9));
        ASSERT_GE(r.confidence, -1e-9);
        ASSERT_LE(r.confidence, 1.0);
        const auto& A = r.profile->A;
        for (std::size_t k = 1; k < A.size(); ++k) ASSERT_GE(A[k], A[k - 1]);
        for (const auto& iv : r.profile->intervals) ASSERT_GE(iv.jump, 0.0);
      }
    }
  }
  EXPECT_GT(hits, rays / 10);  // the cases are not all empty
}

// f(p) = dot(n, p) sampled on an oblique grid: trilinear interpolation reproduces a linear
// function exactly, so a TF that turns opaque at f = 0 has its surface exactly on that
// plane, crossed by the ray at s = -dot(n, o) / dot(n, d).
TEST(Properties, StepHalvingMovesThePickByAtMostAboutOneStepAndTheErrorShrinks) {
  core::Grid g = picking_test::cubeGrid(40, 1.0, picking_test::rotation({1, -2, 0.5}, 33));
  const Vec3 n = normalized({0.4, -0.3, 0.85});
  phantom::Voxels v;
  v.grid = g;
  v.type = core::VoxelType::Float32;
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) v.floatVoxels.push_back(static_cast<float>(dot(n, g.indexToLps(i, j, k))));
  TransferFunction tf;
  tf.scalarOpacity.points = {{-30, 0}, {0, 0}, {0.01, 0.3}, {8, 0.3}, {8.01, 0}, {30, 0}};

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const double steps[] = {1.0, 0.5, 0.25, 0.125};
  double meanError[4] = {0, 0, 0, 0};
  int rays = 0;
  while (rays < 300) {
    const Vec3 d = normalized({u(rng), u(rng), u(rng)});
    if (dot(n, d) < 0.4) continue;  // towards growing f, not too grazing
    const Vec3 through = Vec3{6 * u(rng), 6 * u(rng), 6 * u(rng)};
    const Ray ray{through - (3.0 - dot(n, through)) / dot(n, d) * d - 30.0 * d, d};
    const double truth = -dot(n, ray.originLps) / dot(n, d);
    double front[4];
    for (int i = 0; i < 4; ++i) {
      PickOptions o;
      o.position = Position::Front;
      const PickResult r = Picker(picking_test::sceneOf(v, tf, steps[i])).pick(ray, o);
      ASSERT_TRUE(r.hit);
      front[i] = r.s;
      const double error = std::abs(front[i] - truth);
      EXPECT_LE(error, steps[i] + 0.02) << "step " << steps[i];
      meanError[i] += error / 300;
      if (i > 0) {
        EXPECT_LE(std::abs(front[i] - front[i - 1]), steps[i - 1] + 0.02) << "halving " << steps[i - 1];
      }
    }
    ++rays;
  }
  for (int i = 1; i < 4; ++i) EXPECT_LT(meanError[i], 0.75 * meanError[i - 1]) << "step " << steps[i];
}
