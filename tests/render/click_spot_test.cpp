// The same-spot test of click-to-slice: within 3 logical px and with an unchanged camera,
// a second click is the same spot; one more pixel or any camera move makes it a new pick.
#include <gtest/gtest.h>

#include "render/click_spot.h"

namespace {

render::ClickSpot spot(double x, double y) {
  render::ClickSpot s;
  s.xLogical = x;
  s.yLogical = y;
  s.camera.positionLps = {0, -500, 0};
  s.camera.focalPointLps = {0, 0, 0};
  s.camera.viewUp = {0, 0, 1};
  s.camera.viewAngleDeg = 30;
  return s;
}

TEST(ClickSpot, WithinThreeLogicalPixelsIsTheSameSpot) {
  EXPECT_TRUE(render::sameSpot(spot(100, 80), spot(100, 80)));
  EXPECT_TRUE(render::sameSpot(spot(100, 80), spot(103, 80)));
  EXPECT_TRUE(render::sameSpot(spot(100, 80), spot(101.5, 82)));  // 2.5 px diagonally
  EXPECT_FALSE(render::sameSpot(spot(100, 80), spot(102.2, 82.2)));  // 3.11 px
  EXPECT_FALSE(render::sameSpot(spot(100, 80), spot(100, 76.9)));
}

TEST(ClickSpot, AnyCameraMoveMakesANewPick) {
  const render::ClickSpot a = spot(100, 80);
  render::ClickSpot b = a;
  b.camera.positionLps.x += 1e-3;
  EXPECT_FALSE(render::sameSpot(a, b));
  b = a;
  b.camera.viewUp = core::normalized({0.001, 0, 1});
  EXPECT_FALSE(render::sameSpot(a, b));
  b = a;
  b.camera.viewAngleDeg = 30.01;
  EXPECT_FALSE(render::sameSpot(a, b));
  b = a;
  b.camera.parallel = true;
  EXPECT_FALSE(render::sameSpot(a, b));
  b = a;
  b.camera.focalPointLps.z = 1e-7;  // below 1e-6 mm: the same camera
  EXPECT_TRUE(render::sameSpot(a, b));
}

}  // namespace
