// The trace (picking/trace.h) against analytic centrelines: helix, tortuous vessel, the
// demo's aorta and iliac, on oblique and anisotropic grids; a crossing vessel in front that
// wins plain WYSIWYP, fog, gaps, and strokes over nothing.
#include <gtest/gtest.h>

#include <stdexcept>

#include "phantom/anatomy.h"
#include "phantom/centreline.h"
#include "picking/trace.h"
#include "picking_fixture.h"
#include "trace_fixture.h"

using namespace picking;
using namespace picking_test;

namespace {

// Angio-like TF: the contrast vessel (300) fairly opaque, 150 faint; 0 is empty.
TransferFunction vesselTf(double backgroundAlpha = 0.0) {
  TransferFunction tf;
  tf.name = "vessels";
  tf.scalarOpacity.points = {{0, backgroundAlpha}, {60, backgroundAlpha}, {110, 0.1},
                             {200, 0.1},           {260, 0.45},          {400, 0.45}};
  return tf;
}

// A grid of spacing sp, rotated by `rot`, covering the box [lo, hi] (LPS) with a margin.
core::Grid gridAround(Vec3 lo, Vec3 hi, Vec3 sp, Mat3 rot) {
  // The box's corners in the rotated frame give the index extent.
  Mat3 inv = kIdentity3;
  if (!inverse(rot, inv)) throw std::invalid_argument("singular rotation");
  Vec3 mn{1e9, 1e9, 1e9}, mx{-1e9, -1e9, -1e9};
  for (int c = 0; c < 8; ++c) {
    const Vec3 p{c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z};
    const Vec3 q = mul(inv, p);
    for (int a = 0; a < 3; ++a) mn[a] = std::min(mn[a], q[a]), mx[a] = std::max(mx[a], q[a]);
  }
  core::Grid g;
  g.spacingMm = sp;
  g.direction = rot;
  for (int a = 0; a < 3; ++a) g.dims[a] = static_cast<int>(std::ceil((mx[a] - mn[a]) / sp[a])) + 1;
  g.originLps = mul(rot, mn);
  return g;
}

double maxSpacing(const core::Grid& g) { return std::max({g.spacingMm.x, g.spacingMm.y, g.spacingMm.z}); }

struct Deviation {
  double maxPointMm = 0, maxCurveMm = 0;
  int points = 0;
};

Deviation deviation(const phantom::Centreline& c, const TraceResult& r) {
  Deviation d;
  for (const auto& p : r.points)
    if (p) {
      d.maxPointMm = std::max(d.maxPointMm, phantom::distanceToCentreline(c, *p));
      ++d.points;
    }
  for (const Vec3& p : r.curve) d.maxCurveMm = std::max(d.maxCurveMm, phantom::distanceToCentreline(c, p));
  return d;
}

// The curve's ends land near the stroke's ends (arc length along c between them).
void expectCovers(const phantom::Centreline& c, const Polyline& curve, double ta, double tb, double tolMm) {
  ASSERT_GE(curve.size(), 2u);
  double t0 = 0, t1 = 0;
  phantom::distanceToCentreline(c, curve.front(), &t0);
  phantom::distanceToCentreline(c, curve.back(), &t1);
  EXPECT_NEAR(t0 * c.lengthMm, ta * c.lengthMm, tolMm);
  EXPECT_NEAR(t1 * c.lengthMm, tb * c.lengthMm, tolMm);
}

TEST(Trace, HelixOnAnObliqueAnisotropicGrid) {
  const phantom::Centreline c = phantom::helix({0, 0, 0}, {0.2, 0.1, 1}, 14, 32, 1.5);
  phantom::Phantom p;
  phantom::addTube(p, c, 2.5, 300, "helix");
  const core::Grid g = gridAround({-20, -20, -30}, {20, 20, 30}, {0.7, 0.7, 1.2}, rotation({1, 2, 3}, 25));
  const phantom::Voxels v = picking_test::voxelize(p, g);
  const Picker picker(sceneOf(v, vesselTf()));
  // Seen from the side (20 degrees off), the helix is a sinusoid whose depth swings by 28 mm.
  const Vec3 view = mul(rotation({0, 0, 1}, 20), {0, 1, 0.15});
  const TraceResult r = trace(picker, strokeAlong(c, view, 0.05, 0.95, 300));
  const Deviation d = deviation(c, r);
  EXPECT_EQ(r.status, TraceStatus::Tracing);
  EXPECT_GE(d.points, 290);
  // Each ray's pick is the middle of its chord through the tube: inside the tube, but off
  // its axis where the ray grazes a bend. The curve, recentred, is on the axis.
  EXPECT_LE(d.maxPointMm, 2.5 + 0.5 * maxSpacing(g));  // partial-volume edge
  EXPECT_LE(d.maxCurveMm, maxSpacing(g));
  expectCovers(c, r.curve, 0.05, 0.95, 3.0);
}

// A tortuous vessel and a thicker, fainter one crossing 14 mm in front of it.
struct CrossingCase {
  phantom::Centreline vessel = phantom::tortuous({-35, 0, -5}, {35, 0, 5}, 6, 3, 4, 2);
  Vec3 view{0.1, 1, -0.2};  // rays run towards +y: the crossing vessel is at lower y
  Vec3 crossingCentre{0, -14, 0};
  double crossingRadius = 6;
  phantom::Phantom phantom(double gapT0 = -1, double gapT1 = -1) const {
    phantom::Phantom p;
    if (gapT0 < 0) {
      phantom::addTube(p, vessel, 2.0, 300, "vessel");
    } else {
      phantom::addTube(p, vessel, 2.0, 300, "vessel", 0, gapT0, 200);
      // (each capsule cap reaches 2 mm into the gap)
      phantom::addTube(p, vessel, 2.0, 300, "vessel", gapT1, 1, 200);
    }
    return p;
  }
  void addCrossing(phantom::Phantom& p) const {
    p.add(phantom::Cylinder{crossingCentre + Vec3{0, 0, -40}, crossingCentre + Vec3{0, 0, 40}, crossingRadius}, 150,
          "crossing");
  }
  core::Grid grid() const {
    return gridAround({-40, -22, -25}, {40, 12, 25}, {0.8, 0.8, 1.0}, rotation({0, 1, 1}, 15));
  }
};

TEST(Trace, StaysOnItsVesselWhereAThickerOneCrossesInFront) {
  const CrossingCase k;
  phantom::Phantom p = k.phantom();
  k.addCrossing(p);
  const phantom::Voxels v = picking_test::voxelize(p, k.grid());
  const Scene scene = sceneOf(v, vesselTf());
  const Picker picker(scene);
  const std::vector<Ray> rays = strokeAlong(k.vessel, k.view, 0.1, 0.9, 250);
  const TraceResult r = trace(picker, rays);

  // The crossing vessel's axis runs along z at x = 0: the rays whose line passes within
  // its radius of that axis cross it, and plain WYSIWYP picks the crossing vessel there.
  int crossingRays = 0, wysiwypOnCrossing = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    const Vec3 o = rays[i].originLps + ((k.crossingCentre.y - rays[i].originLps.y) / normalized(rays[i].direction).y) *
                                           normalized(rays[i].direction);
    if (std::abs(o.x - k.crossingCentre.x) > 0.5 * k.crossingRadius) continue;
    ++crossingRays;
    const PickResult plain = picker.pick(rays[i]);
    ASSERT_TRUE(plain.hit);
    const double fromCrossingAxis = std::hypot(plain.positionLps.x - k.crossingCentre.x,
                                               plain.positionLps.y - k.crossingCentre.y);
    if (fromCrossingAxis < k.crossingRadius) ++wysiwypOnCrossing;
    ASSERT_TRUE(r.points[i].has_value()) << "ray " << i << " lost the vessel at the crossing";
    EXPECT_LE(phantom::distanceToCentreline(k.vessel, *r.points[i]), 2 * 1.0) << "ray " << i;
  }
  EXPECT_GE(crossingRays, 10);
  EXPECT_EQ(wysiwypOnCrossing, crossingRays) << "plain WYSIWYP should pick the crossing vessel";
  const Deviation d = deviation(k.vessel, r);
  EXPECT_EQ(r.status, TraceStatus::Tracing);
  EXPECT_LE(d.maxPointMm, 2.0);
  EXPECT_LE(d.maxCurveMm, 1.0);
  expectCovers(k.vessel, r.curve, 0.1, 0.9, 3.0);
}

TEST(Trace, FollowsTheVesselThroughFog) {
  const CrossingCase k;
  const phantom::Voxels v = picking_test::voxelize(k.phantom(), k.grid());
  const Picker picker(sceneOf(v, vesselTf(0.004)));
  const TraceResult r = trace(picker, strokeAlong(k.vessel, k.view, 0.1, 0.9, 200));
  const Deviation d = deviation(k.vessel, r);
  EXPECT_EQ(r.status, TraceStatus::Tracing);
  EXPECT_GE(d.points, 190);
  EXPECT_LE(d.maxPointMm, 2.0);
  EXPECT_LE(d.maxCurveMm, 1.0);
}

TEST(Trace, BridgesAShortGapAndEndsAtALongOne) {
  const CrossingCase k;
  const std::vector<Ray> rays = strokeAlong(k.vessel, k.view, 0.1, 0.9, 200);
  {
    // A 5 mm gap (t 0.46-0.56 of the 90 mm vessel, less the caps) is bridged.
    const phantom::Voxels v = picking_test::voxelize(k.phantom(0.46, 0.56), k.grid());
    const Picker picker(sceneOf(v, vesselTf()));
    const TraceResult r = trace(picker, rays);
    int nulls = 0;
    for (const auto& q : r.points) nulls += !q;
    EXPECT_GE(nulls, 3);
    EXPECT_EQ(r.status, TraceStatus::Tracing);
    EXPECT_LE(deviation(k.vessel, r).maxPointMm, 2.0);
    expectCovers(k.vessel, r.curve, 0.1, 0.9, 3.0);
  }
  {
    // A 20 mm gap ends the trace: nothing after it, the curve stops before it.
    const phantom::Voxels v = picking_test::voxelize(k.phantom(0.40, 0.64), k.grid());
    const Picker picker(sceneOf(v, vesselTf()));
    Tracer tracer(picker);
    TraceStep last;
    for (const Ray& ray : rays) last = tracer.add(ray);
    EXPECT_EQ(last.status, TraceStatus::Ended);
    EXPECT_FALSE(last.point.has_value());
    const Polyline curve = tracer.curve();
    ASSERT_GE(curve.size(), 2u);
    double tEnd = 0;
    phantom::distanceToCentreline(k.vessel, curve.back(), &tEnd);
    EXPECT_LT(tEnd, 0.41);
    for (size_t i = rays.size() / 2; i < rays.size(); ++i) EXPECT_FALSE(tracer.points()[i].has_value()) << i;
  }
}

TEST(Trace, SeesTheScenesClipping) {
  // The renderer's clip plane keeps x <= 10: the trace ends where the vessel is cut away.
  const CrossingCase k;
  const phantom::Voxels v = picking_test::voxelize(k.phantom(), k.grid());
  Scene scene = sceneOf(v, vesselTf());
  scene.clipPlanes = {{{10, 0, 0}, {-1, 0, 0}}};
  const Picker picker(scene);
  const TraceResult r = trace(picker, strokeAlong(k.vessel, k.view, 0.1, 0.9, 200));
  EXPECT_EQ(r.status, TraceStatus::Ended);
  int points = 0;
  for (const auto& q : r.points)
    if (q) {
      ++points;
      EXPECT_LE(q->x, 10.0 + 1e-6);
    }
  EXPECT_GE(points, 100);
  ASSERT_GE(r.curve.size(), 2u);
  EXPECT_GT(r.curve.back().x, 5.0);
}

TEST(Trace, AStrokeOverNothingGivesAStatusAndNoCurve) {
  const CrossingCase k;
  const phantom::Voxels v = picking_test::voxelize(k.phantom(), k.grid());
  const Picker picker(sceneOf(v, vesselTf()));
  // Rays 15 mm above the vessel, and rays that miss the volume.
  std::vector<Ray> rays;
  for (int i = 0; i < 50; ++i) rays.push_back({{-30.0 + i, -100, 18}, {0, 1, 0}});
  for (int i = 0; i < 10; ++i) rays.push_back({{-30.0 + i, -100, 500}, {0, 1, 0}});
  const TraceResult r = trace(picker, rays);
  EXPECT_EQ(r.status, TraceStatus::NotStarted);
  EXPECT_TRUE(r.curve.empty());
  ASSERT_EQ(r.points.size(), rays.size());
  for (const auto& q : r.points) EXPECT_FALSE(q.has_value());
}

TEST(Trace, DemoAortaIntoTheLeftIliac) {
  // The demo anatomy around the aorta's lower end, at the demo's 1.5 x 1.5 x 2 mm.
  core::Grid g;
  g.spacingMm = {1.5, 1.5, 2.0};
  g.originLps = {-60, -40, -210};
  g.dims = {110, 70, 130};
  phantom::VoxelizeOptions o;
  o.supersample = 2;
  o.threads = 2;
  const phantom::Voxels v = phantom::voxelize(phantom::demoAnatomy(), g, o);
  const Picker picker(sceneOf(v, preset("ct-angio")));
  const phantom::Centreline axis = phantom::polylineCentreline(phantom::demoAortoIliacAxis(true));
  // From z = -45 (below the superior mesenteric artery, which covers the aorta there in
  // this view) down the aorta, through the bifurcation, to z = -185 on the left iliac, seen
  // from the front and 27 degrees to the right (looking posterior and to the patient's right).
  const double tTop = (400 + 45) / axis.lengthMm;
  const double tEnd = 1 - 15 / axis.lengthMm;
  const std::vector<Ray> stroke = strokeAlong(axis, {-0.5, 1, 0}, tTop, tEnd, 250);
  const TraceResult r = trace(picker, stroke);
  const Deviation d = deviation(axis, r);
  EXPECT_EQ(r.status, TraceStatus::Tracing);
  EXPECT_GE(d.points, 240);
  expectCovers(axis, r.curve, tTop, tEnd, 6.0);
  // The axis polyline turns sharply at the bifurcation, where the lumen is a 12 mm sphere
  // and the two 7 mm iliacs still overlap for 13.5 mm below it; a smooth centreline cuts
  // that corner: within 16 mm of it the curve must stay inside the lumen, everywhere else
  // within two voxels of the axis.
  const Vec3 bifurcation = phantom::demoAortoIliacAxis(true)[1];
  for (const Vec3& q : r.curve) {
    const double e = phantom::distanceToCentreline(axis, q);
    if (norm(q - bifurcation) < 16)
      EXPECT_LE(e, 12.0);
    else
      EXPECT_LE(e, 2 * 2.0) << q.x << " " << q.y << " " << q.z;
  }
  // Without recentring the curve runs along the opaque aorta's visible front (radius 12 mm),
  // far off its axis.
  TraceOptions plain;
  plain.recentre = false;
  double worst = 0;
  for (const Vec3& q : trace(picker, stroke, plain).curve) worst = std::max(worst, phantom::distanceToCentreline(axis, q));
  EXPECT_GT(worst, 6.0);
}

}  // namespace
