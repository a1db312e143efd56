// Surfaces in the pick (the paper's section 4.4): exact crossings, the hierarchy against brute
// force, edges and vertices counted once, and translucent shells composited with the volume.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <random>

#include "phantom/model.h"
#include "picking/pick.h"
#include "picking/surface.h"
#include "tests/picking/icosphere.h"
#include "tests/picking/picking_fixture.h"

namespace {

using core::Vec3;
using picking::Method;
using picking::PickOptions;
using picking::PickResult;
using picking::Picker;
using picking::Position;
using picking_test::cubeGrid;
using picking_test::icosphere;
using picking_test::sceneOf;

constexpr double kSurfaceTolMm = 0.05;  // a surface pick against the exact crossing
constexpr double kVoxelMm = 1.0;

Vec3 unitVector(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return core::normalized({g(rng), g(rng), g(rng)});
}

std::vector<double> bvhCrossings(const picking::SurfaceBvh& bvh, Vec3 o, Vec3 u) {
  std::vector<picking::SurfaceCrossing> c;
  bvh.crossings(o, u, 0, INFINITY, 0, c);
  std::vector<double> s;
  for (const auto& x : c) s.push_back(x.s);
  return s;
}

TEST(SurfaceIntersection, MollerTrumboreMatchesThePlane) {
  const Vec3 a{0, 0, 5}, b{10, 0, 5}, c{0, 10, 5};
  const auto h = picking::intersectTriangle({2, 3, -1}, {0, 0, 1}, a, b, c);
  ASSERT_TRUE(h.hit);
  EXPECT_DOUBLE_EQ(h.s, 6.0);
  EXPECT_NEAR(h.u, 0.2, 1e-15);
  EXPECT_NEAR(h.v, 0.3, 1e-15);
  EXPECT_FALSE(picking::intersectTriangle({8, 8, -1}, {0, 0, 1}, a, b, c).hit);  // outside
  EXPECT_FALSE(picking::intersectTriangle({2, 3, -1}, {1, 0, 0}, a, b, c).hit);  // parallel
  const auto behind = picking::intersectTriangle({2, 3, 9}, {0, 0, 1}, a, b, c);
  ASSERT_TRUE(behind.hit);  // s < 0: the caller's range decides
  EXPECT_DOUBLE_EQ(behind.s, -4.0);
}

// A mesh's hierarchy is built once while the mesh lives: the same mesh prepared again (the
// next click's picker) gets the same hierarchy object; another mesh of other triangles, even
// one made after the first is gone (its address possibly reused), gets its own, whose
// crossings are that mesh's (against a hierarchy built directly).
TEST(SurfaceIntersection, AMeshsHierarchyIsKeptWhileTheMeshLives) {
  auto first = std::make_shared<const picking::TriangleMesh>(icosphere({0, 0, 0}, 10, 2));
  std::vector<picking::Surface> scene{{first, 0.5, {1, 1, 1}, "first"}};
  EXPECT_FALSE(picking::surfacePrepared(first));
  const auto a = picking::prepareSurfaces(scene);
  EXPECT_TRUE(picking::surfacePrepared(first));
  const auto b = picking::prepareSurfaces(scene);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].get(), b[0].get()) << "built once";
  const picking::SurfaceBvh* firstBvh = a[0].get();
  scene.clear();
  first.reset();
  for (int k = 0; k < 4; ++k) {
    auto other = std::make_shared<const picking::TriangleMesh>(icosphere({0, 0, 3.0 * k}, 4 + k, 2));
    EXPECT_FALSE(picking::surfacePrepared(other)) << k;
    const auto c = picking::prepareSurfaces({{other, 0.5, {1, 1, 1}, "other"}});
    const picking::SurfaceBvh direct(*other);
    EXPECT_EQ(bvhCrossings(*c[0], {0.1, 0.2, -50}, {0, 0, 1}), bvhCrossings(direct, {0.1, 0.2, -50}, {0, 0, 1})) << k;
    if (c[0].get() == firstBvh) ADD_FAILURE() << "a gone mesh's hierarchy given to another";
  }
}

// Random rays through an icosphere: the BVH finds exactly the brute-force crossings (after
// merging duplicates on shared edges), two per ray through the inside, on the sphere to its sagitta.
TEST(SurfaceIntersection, BvhMatchesBruteForceOnAnIcosphere) {
  const Vec3 centre{3, -2, 5};
  const double r = 12;
  const auto mesh = icosphere(centre, r, 4);  // 5120 triangles
  const picking::SurfaceBvh bvh(mesh);
  double innerRadius = r;  // the closest face plane to the centre
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.verticesLps[t[0]], n = core::normalized(core::cross(mesh.verticesLps[t[1]] - a, mesh.verticesLps[t[2]] - a));
    innerRadius = std::min(innerRadius, std::abs(core::dot(a - centre, n)));
  }
  EXPECT_GT(innerRadius, r - 0.05);  // the mesh is a good sphere (sagitta below 0.05 mm)
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> off(-0.95 * r, 0.95 * r);
  int rays = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 u = unitVector(rng);
    Vec3 a = unitVector(rng);
    a = core::normalized(a - core::dot(a, u) * u);
    const double d = std::abs(off(rng));
    const Vec3 o = centre + d * a - 40.0 * u;
    const auto brute = picking_test::bruteForceCrossings(mesh, o, u);
    const auto fast = bvhCrossings(bvh, o, u);
    ASSERT_FALSE(fast.empty());
    // Brute force may list an edge crossing twice; the BVH once.
    std::vector<double> merged;
    for (double s : brute)
      if (merged.empty() || s - merged.back() > bvh.mergeToleranceMm()) merged.push_back(s);
    ASSERT_EQ(fast.size(), merged.size()) << "ray " << i;
    ASSERT_EQ(fast.size(), 2u) << "ray " << i;
    for (std::size_t k = 0; k < fast.size(); ++k) EXPECT_NEAR(fast[k], merged[k], 1e-9);
    // On the analytic sphere to within the faces' sagitta: between the faces' inner radius
    // and r from the centre.
    for (double sk : fast) {
      const double dist = core::norm(o + sk * u - centre);
      EXPECT_GE(dist, innerRadius - 1e-9);
      EXPECT_LE(dist, r + 1e-9);
    }
    ++rays;
  }
  EXPECT_EQ(rays, 2000);
}

// Rays exactly through vertices and edge midpoints (shared by 5-6 or 2 triangles) count once.
TEST(SurfaceIntersection, RayThroughAVertexOrAnEdgeCountsOnce) {
  const Vec3 centre{0, 0, 0};
  const auto mesh = icosphere(centre, 10, 2);
  const picking::SurfaceBvh bvh(mesh);
  int checked = 0;
  for (std::size_t i = 0; i < mesh.verticesLps.size(); i += 7) {  // vertices (antipodal ones too)
    const Vec3 p = mesh.verticesLps[i];
    const Vec3 u = core::normalized(centre - p);
    const auto s = bvhCrossings(bvh, p - 30.0 * u, u);
    ASSERT_EQ(s.size(), 2u) << "vertex " << i;
    EXPECT_NEAR(s[0], 30.0, 1e-9);
    EXPECT_NEAR(s[1], 50.0, 1e-9);
    ++checked;
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 11) {  // edge midpoints, oblique rays
    const Vec3 a = mesh.verticesLps[mesh.triangles[t][0]], b = mesh.verticesLps[mesh.triangles[t][1]];
    const Vec3 m = 0.5 * (a + b);
    const Vec3 u = core::normalized(Vec3{0.3, -0.2, 0.1} - m);
    const auto s = bvhCrossings(bvh, m - 30.0 * u, u);
    ASSERT_EQ(s.size(), 2u) << "edge of triangle " << t;
    EXPECT_NEAR(s[0], 30.0, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

// 100k+ triangles: crossings cost microseconds per ray (Release; printed for the docs).
TEST(SurfaceIntersection, HundredThousandTrianglesCostMicrosecondsPerRay) {
  const auto mesh = icosphere({0, 0, 0}, 50, 7);  // 327 680 triangles
  const auto t0 = std::chrono::steady_clock::now();
  const picking::SurfaceBvh bvh(mesh);
  const auto t1 = std::chrono::steady_clock::now();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> off(-45, 45);
  std::vector<picking::SurfaceCrossing> c;
  const int n = 20000;
  std::size_t total = 0;
  for (int i = 0; i < n; ++i) {
    c.clear();
    bvh.crossings({off(rng), off(rng), -200}, core::normalized({0.1, 0.05, 1}), 0, INFINITY, 0, c);
    total += c.size();
  }
  const auto t2 = std::chrono::steady_clock::now();
  const double buildMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double perRayUs = std::chrono::duration<double, std::micro>(t2 - t1).count() / n;
  std::printf("[surface bvh] %d triangles, %d nodes: build %.1f ms, %.2f us per ray (%.2f crossings)\n",
              bvh.triangleCount(), bvh.nodeCount(), buildMs, perRayUs, double(total) / n);
  EXPECT_GT(total, std::size_t(n));  // most rays cross twice
  EXPECT_LT(perRayUs, 100.0);        // generous for a shared VM and sanitizers
}

struct ShellScene {
  phantom::Phantom phantom;
  phantom::Voxels voxels;
  picking::Scene scene;
  std::shared_ptr<const picking::TriangleMesh> shell;
};

// A bright sphere (r 8 mm, 1000 HU, opacity 0.9 per mm) in a 48 mm box, and an icosphere
// shell (r 18 mm) around it.
ShellScene shellScene(double shellOpacity) {
  ShellScene s;
  s.phantom.add(phantom::Sphere{{0, 0, 0}, 8}, 1000, "sphere");
  s.voxels = picking_test::voxelize(s.phantom, cubeGrid(48, kVoxelMm));
  s.scene = sceneOf(s.voxels, picking_test::stepTf(500, 0.9, 50), 0.5);
  s.shell = std::make_shared<picking::TriangleMesh>(icosphere({0, 0, 0}, 18, 4));
  s.scene.surfaces.push_back({s.shell, shellOpacity, {1, 0, 0}, "shell"});
  return s;
}

double sphereEntry(const phantom::Phantom& p, const picking::Ray& ray) {
  for (const auto& sp : p.spans(ray))
    if (sp.name == "sphere" && !sp.spans.empty()) return sp.spans.front().entryMm;
  return NAN;
}

TEST(SurfacePick, FaintShellInFrontOfTheSpherePicksTheSphere) {
  const ShellScene s = shellScene(0.1);
  const Picker picker(s.scene);
  const picking::Ray ray{{1.3, 0.7, -60}, {0, 0, 1}};
  PickOptions o;
  o.position = Position::Front;
  const PickResult r = picker.pick(ray, o);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.kind, PickResult::Kind::Volume);
  EXPECT_EQ(r.surface, -1);
  EXPECT_EQ(r.surfaceCrossings, 2);
  EXPECT_NEAR(r.sFront, sphereEntry(s.phantom, ray), 0.5 * kVoxelMm);
  // The runner-up is the shell's front crossing: 0.1 of the pixel.
  EXPECT_NEAR(r.runnerUpJump, 0.1, 1e-12);
  EXPECT_LT(r.jump, 0.9);  // the shell took its share first
}

TEST(SurfacePick, StrongShellInFrontOfTheSpherePicksTheShell) {
  const ShellScene s = shellScene(0.8);
  const Picker picker(s.scene);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> off(-5, 5);
  for (int i = 0; i < 50; ++i) {
    const picking::Ray ray{{off(rng), off(rng), -60}, {0.05, -0.03, 1}};
    const PickResult r = picker.pick(ray);
    ASSERT_TRUE(r.hit);
    ASSERT_EQ(r.kind, PickResult::Kind::Surface);
    EXPECT_EQ(r.surface, 0);
    EXPECT_GE(r.triangle, 0);
    const auto truth = picking_test::bruteForceCrossings(*s.shell, ray.originLps, core::normalized(ray.direction));
    ASSERT_FALSE(truth.empty());
    EXPECT_NEAR(r.s, truth.front(), kSurfaceTolMm);
    EXPECT_NEAR(core::norm(r.positionLps - (ray.originLps + truth.front() * core::normalized(ray.direction))), 0,
                kSurfaceTolMm);
    EXPECT_DOUBLE_EQ(r.sFront, r.s);
    EXPECT_DOUBLE_EQ(r.sBack, r.s);
    EXPECT_NEAR(r.jump, 0.8, 1e-12);
  }
}

// Away from the sphere only the two shell crossings are visible: the front one (0.5) beats
// the back one (0.25). And a ray that misses the volume's box still picks the shell.
TEST(SurfacePick, ShellAloneAndOutsideTheVolume) {
  ShellScene s = shellScene(0.5);
  const Picker picker(s.scene);
  const PickResult r = picker.pick({{0, 14, -60}, {0, 0, 1}});
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.kind, PickResult::Kind::Surface);
  EXPECT_NEAR(r.jump, 0.5, 1e-12);
  EXPECT_NEAR(r.runnerUpJump, 0.25, 1e-12);
  EXPECT_NEAR(r.finalOpacity, 0.75, 1e-12);
  // A shell bigger than the 48 mm box: the ray passes beside the box.
  s.shell = std::make_shared<picking::TriangleMesh>(icosphere({0, 0, 0}, 60, 3));
  s.scene.surfaces = {{s.shell, 0.5, {1, 1, 1}, "big"}};
  const PickResult outside = Picker(s.scene).pick({{0, 40, -100}, {0, 0, 1}});
  ASSERT_TRUE(outside.hit);
  EXPECT_EQ(outside.kind, PickResult::Kind::Surface);
  EXPECT_EQ(outside.samples, 0);
  EXPECT_NEAR(outside.positionLps.y, 40, 1e-12);
}

// A ray that crosses no surface takes the volume path unchanged: the same result as a
// scene without surfaces, number for number.
TEST(SurfacePick, RaysThatMissEverySurfaceAreUnchanged) {
  ShellScene s = shellScene(0.5);
  s.shell = std::make_shared<picking::TriangleMesh>(icosphere({30, 30, 30}, 3, 2));  // off the ray
  s.scene.surfaces = {{s.shell, 0.5, {1, 1, 1}, "aside"}};
  picking::Scene plain = s.scene;
  plain.surfaces.clear();
  const picking::Ray ray{{1.3, 0.7, -60}, {0.01, 0, 1}};
  for (Method m : {Method::Wysiwyp, Method::FirstHit, Method::Threshold, Method::Isovalue, Method::MaxValue,
                   Method::MaxContribution}) {
    PickOptions o;
    o.method = m;
    const PickResult a = Picker(s.scene).pick(ray, o), b = Picker(plain).pick(ray, o);
    EXPECT_EQ(a.hit, b.hit);
    EXPECT_EQ(a.s, b.s) << picking::methodName(m);
    EXPECT_EQ(a.finalOpacity, b.finalOpacity);
    EXPECT_EQ(a.jump, b.jump);
    EXPECT_EQ(a.surfaceCrossings, 0);
  }
}

// The volume path and the surface path composite the volume alike: with a shell of opacity
// 1e-12 the numbers agree with the plain volume's to rounding.
TEST(SurfacePick, AnAlmostInvisibleShellLeavesTheVolumePickAlone) {
  ShellScene s = shellScene(1e-12);
  picking::Scene plain = s.scene;
  plain.surfaces.clear();
  const picking::Ray ray{{1.3, 0.7, -60}, {0.02, 0.01, 1}};
  for (Position pos : {Position::Front, Position::Centre}) {
    PickOptions o;
    o.position = pos;
    const PickResult a = Picker(s.scene).pick(ray, o), b = Picker(plain).pick(ray, o);
    ASSERT_TRUE(a.hit && b.hit);
    EXPECT_EQ(a.kind, PickResult::Kind::Volume);
    EXPECT_EQ(a.surfaceCrossings, 2);
    EXPECT_NEAR(a.s, b.s, 1e-6);
    EXPECT_NEAR(a.sBack, b.sBack, 1e-6);
    EXPECT_NEAR(a.finalOpacity, b.finalOpacity, 1e-9);
    EXPECT_NEAR(a.jump, b.jump, 1e-9);
  }
}

// The baselines see the crossings too: first hit and the per-sample isovalue stop at a faint
// shell (the failure WYSIWYP avoids), max-value never picks a surface (it has no value).
TEST(SurfacePick, BaselinesWithAShell) {
  const ShellScene s = shellScene(0.1);
  const Picker picker(s.scene);
  const picking::Ray ray{{1.3, 0.7, -60}, {0, 0, 1}};
  const double shellS = picking_test::bruteForceCrossings(*s.shell, ray.originLps, {0, 0, 1}).front();
  PickOptions o;
  o.method = Method::FirstHit;
  PickResult r = picker.pick(ray, o);
  EXPECT_EQ(r.kind, PickResult::Kind::Surface);
  EXPECT_NEAR(r.s, shellS, 1e-9);
  o.method = Method::Isovalue;  // 0.1 > 0.05
  r = picker.pick(ray, o);
  EXPECT_EQ(r.kind, PickResult::Kind::Surface);
  o.method = Method::Threshold;  // 0.5 is reached in the sphere
  r = picker.pick(ray, o);
  EXPECT_EQ(r.kind, PickResult::Kind::Volume);
  EXPECT_NEAR(r.s, sphereEntry(s.phantom, ray), 1.0);
  o.method = Method::MaxValue;
  r = picker.pick(ray, o);
  EXPECT_EQ(r.kind, PickResult::Kind::Volume);
  EXPECT_NEAR(r.maxValue, 1000, 1);
  o.method = Method::MaxContribution;  // one bone sample's share beats 0.1
  r = picker.pick(ray, o);
  EXPECT_EQ(r.kind, PickResult::Kind::Volume);
  const ShellScene strong = shellScene(0.8);
  r = Picker(strong.scene).pick(ray, o);
  EXPECT_EQ(r.kind, PickResult::Kind::Surface);
}

TEST(SurfacePick, BadSurfacesAreRefused) {
  ShellScene s = shellScene(0.5);
  s.scene.surfaces[0].opacity = 1.5;
  EXPECT_THROW(Picker{s.scene}, std::invalid_argument);
  s.scene.surfaces[0].opacity = 0.5;
  auto bad = std::make_shared<picking::TriangleMesh>(*s.shell);
  bad->triangles.push_back({0, 1, static_cast<int>(bad->verticesLps.size())});
  s.scene.surfaces[0].mesh = bad;
  EXPECT_THROW(Picker{s.scene}, std::invalid_argument);
  s.scene.surfaces[0].mesh = nullptr;
  EXPECT_THROW(Picker{s.scene}, std::invalid_argument);
}

}  // namespace
