// Camera + pixel rays (vtkCamera conventions) against hand-computed directions.
#include <gtest/gtest.h>

#include <cmath>

#include "picking/ray.h"

using namespace picking;
using core::normalized;  // called with braced vectors, which argument-dependent lookup cannot see

namespace {
void expectVec(Vec3 a, Vec3 b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
}  // namespace

// Camera 100 mm anterior (-y in LPS) looking at the origin, head (+z) up, 90 degree view
// angle: the image plane at unit distance spans +-1 vertically and +-2 horizontally (2:1).
TEST(CameraRays, PerspectiveThroughCentreEdgesAndCorner) {
  Camera cam;
  cam.positionLps = {0, -100, 0};
  cam.focalPointLps = {0, 0, 0};
  cam.viewUp = {0, 0, 1};
  cam.viewAngleDeg = 90;
  const int w = 400, h = 200;
  // Looking along +y with +z up, screen right is forward x up = (+y) x (+z) = +x.
  Ray r = rayThroughPixel(cam, w, h, 200, 100);
  expectVec(r.originLps, {0, -100, 0});
  expectVec(normalized(r.direction), {0, 1, 0});
  r = rayThroughPixel(cam, w, h, 400, 100);  // right edge: tan = 1 * aspect 2
  expectVec(normalized(r.direction), normalized({2, 1, 0}));
  r = rayThroughPixel(cam, w, h, 200, 0);  // top edge: 45 degrees up
  expectVec(normalized(r.direction), normalized({0, 1, 1}));
  r = rayThroughPixel(cam, w, h, 0.5, 199.5);  // bottom-left pixel centre
  expectVec(normalized(r.direction), normalized({-2 * (1 - 0.5 / 200), 1, -(1 - 0.5 / 100)}));
}

TEST(CameraRays, ParallelRaysShareTheDirectionAndShiftTheOrigin) {
  Camera cam;
  cam.positionLps = {0, 0, 300};
  cam.focalPointLps = {0, 0, 0};
  cam.viewUp = {0, -1, 0};  // looking down -z (feet-ward) with anterior up
  cam.parallel = true;
  cam.parallelScaleMm = 50;
  // forward (0,0,-1) x up (0,-1,0) = (-1, 0, 0): screen right is patient right (-x).
  Ray r = rayThroughPixel(cam, 100, 100, 100, 0);  // top-right corner
  expectVec(normalized(r.direction), {0, 0, -1});
  expectVec(r.originLps, {-50, -50, 300});
  r = rayThroughPixel(cam, 100, 100, 25, 50);
  expectVec(r.originLps, {25, 0, 300});
}

// A view-up that is not orthogonal to the view direction is orthogonalised as VTK does.
TEST(CameraRays, ViewUpIsOrthogonalised) {
  Camera cam;
  cam.positionLps = {0, -10, 0};
  cam.focalPointLps = {0, 0, 0};
  cam.viewUp = {0, 1, 1};
  cam.viewAngleDeg = 90;
  const Ray r = rayThroughPixel(cam, 10, 10, 5, 0);
  expectVec(normalized(r.direction), normalized({0, 1, 1}));
}
