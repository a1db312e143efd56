// Noisy data: the derivative scale keeps one structure from fragmenting into many
// intervals, and the pick stays on the analytic surface.
#include <gtest/gtest.h>

#include "tests/picking/picking_fixture.h"

using namespace picking;

TEST(Noise, WiderDerivativeScaleMergesFragmentsAndKeepsThePick) {
  phantom::Phantom p;
  p.add(phantom::Sphere{{0, 0, 0}, 12}, 300, "organ");
  phantom::VoxelizeOptions vo;
  vo.supersample = 2;
  vo.noiseSigma = 40;
  vo.seed = 9;
  vo.threads = 1;
  const auto v = phantom::voxelize(p, picking_test::cubeGrid(48, 1.0), vo);
  TransferFunction tf;
  tf.scalarOpacity.points = {{-100, 0}, {100, 0}, {400, 0.25}};  // noise inside flickers the opacity
  const Picker picker(picking_test::sceneOf(v, tf, 0.25));
  std::size_t fragments[2] = {0, 0};
  int index = 0;
  for (int scale : {1, 8}) {  // 8 x 0.25 mm: a 2 mm (two-voxel) scale
    PickOptions o;
    o.derivativeScaleSteps = scale;
    o.wantProfile = true;
    o.position = Position::Front;
    for (int i = 0; i < 20; ++i) {
      const Ray ray{{-4.0 + 0.4 * i, 1.0, -60}, {0, 0, 1}};
      const PickResult r = picker.pick(ray, o);
      ASSERT_TRUE(r.hit);
      fragments[index] += r.profile->intervals.size();
      if (scale == 8) {
        EXPECT_EQ(r.profile->intervals.size(), 1u) << "ray " << i;
        const double entry = p.spans(ray)[0].spans.front().entryMm;
        EXPECT_NEAR(r.s, entry, 1.0) << "ray " << i;
      }
    }
    ++index;
  }
  EXPECT_LT(2 * fragments[1], fragments[0]);  // at least halves the fragments
}
