// Straightened and stretched CPR of tubes of known radius along analytic centrelines.
#include <gtest/gtest.h>

#include <stdexcept>

#include "reformat/curve_frames.h"
#include "reformat/curved_reformat.h"
#include "tube_volume.h"

using namespace reformat;
using namespace reformat_test;

namespace {

TEST(CurvedReformat, StraightenedHelixTubeIsCentredFullWidthAndFullLength) {
  const TubeVolume& v = helixTube();
  CprOptions o;
  o.widthMm = 20;
  o.pixelMm = 0.25;
  const Image img = curvedReformat(v.view(), sampled(helixAxis(), 800), o);
  ASSERT_EQ(img.width % 2, 1);
  // Length down the image: the curve's arc length within 2% (a 0.25 mm pixel per row).
  EXPECT_NEAR((img.height - 1) * img.pixelYMm, helixAxis().lengthMm, 0.02 * helixAxis().lengthMm);
  // Every row crosses the lumen centred on the middle column with the tube's diameter; the
  // first and last rows sit on the capped ends, skip a radius there.
  const int skip = static_cast<int>(std::ceil(kRadius / o.pixelMm));
  double worstCentre = 0, worstDiameter = 0;
  for (int y = skip; y < img.height - skip; ++y) {
    double l = 0, r = 0;
    ASSERT_TRUE(rowLumen(&img.values[size_t(y) * img.width], img.width, 0.5 * kLumen, l, r)) << "row " << y;
    worstCentre = std::max(worstCentre, std::abs(0.5 * (l + r) - img.width / 2) * o.pixelMm);
    worstDiameter = std::max(worstDiameter, std::abs((r - l) * o.pixelMm - 2 * kRadius));
  }
  RecordProperty("worst_centre_mm", std::to_string(worstCentre));
  RecordProperty("worst_diameter_mm", std::to_string(worstDiameter));
  EXPECT_LE(worstCentre, 0.5 * v.finestMm());
  EXPECT_LE(worstDiameter, 0.5 * v.finestMm());
}

TEST(CurvedReformat, RotationTurnsTheRowsAboutTheCurve) {
  // A straight tube along z with a 1.5 mm marker 6 mm anterior (-y) of its axis at z = 0:
  // the first normal is anterior, so at 0 degrees the marker is 6 mm right of the middle
  // column, at 180 degrees 6 mm left, at 90 degrees out of the image.
  phantom::Phantom p;
  p.add(phantom::Cylinder{{0, 0, -20}, {0, 0, 20}, kRadius}, kLumen, "tube");
  p.add(phantom::Sphere{{0, -6, 0}, 1.5}, kLumen, "marker");
  const TubeVolume v = tubeVolume(p, obliqueGrid(16, {0.7, 0.7, 1.2}, rotation({1, 1, 0}, 20)));
  const picking::Polyline axis{{0, 0, -15}, {0, 0, 15}};
  CprOptions o;
  o.widthMm = 20;
  o.pixelMm = 0.25;
  auto markerColumn = [&](double deg) {
    o.rotationDeg = deg;
    const Image img = curvedReformat(v.view(), axis, o);
    const int row = static_cast<int>(std::lround(15 / o.pixelMm));  // z = 0
    int best = -1;
    for (int x = 0; x < img.width; ++x)
      if (std::abs(x - img.width / 2) * o.pixelMm > kRadius + 1 && img.at(x, row) > 0.5 * kLumen &&
          (best < 0 || img.at(x, row) > img.at(best, row)))
        best = x;
    return best < 0 ? 0.0 : (best - img.width / 2) * o.pixelMm;
  };
  EXPECT_NEAR(markerColumn(0), 6.0, 0.5);
  EXPECT_NEAR(markerColumn(180), -6.0, 0.5);
  EXPECT_EQ(markerColumn(90), 0.0);
  // 180 degrees mirrors every row about the middle column.
  o.rotationDeg = 0;
  const Image a = curvedReformat(v.view(), axis, o);
  o.rotationDeg = 180;
  const Image b = curvedReformat(v.view(), axis, o);
  double worst = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) worst = std::max(worst, double(std::abs(a.at(x, y) - b.at(a.width - 1 - x, y))));
  EXPECT_LT(worst, 1e-3 * kLumen);
}

TEST(CurvedReformat, StretchedRowsKeepOneDirection) {
  // A vessel snaking in the x-z plane: anterior (-y) is perpendicular to it everywhere, so
  // unrotated stretched and straightened CPR are the same image. Rotated by 90 degrees the
  // stretched rows run in the plane along one direction d: a row crosses the tube obliquely,
  // over 2r / sqrt(1 - (t.d)^2) where t is the tangent there.
  const phantom::Centreline c = phantom::tortuous({-20, 0, 0}, {20, 0, 0}, 6, 2, 0, 1);
  phantom::Phantom p;
  phantom::addTube(p, c, kRadius, kLumen, "vessel", 0, 1, 160);
  const TubeVolume v = tubeVolume(p, obliqueGrid(22, {0.6, 0.6, 0.9}, rotation({0, 1, 2}, 30)));
  const picking::Polyline line = sampled(c, 400);
  CprOptions o;
  o.widthMm = 24;
  o.pixelMm = 0.25;
  const Image straightened = curvedReformat(v.view(), line, o);
  o.mode = CprMode::Stretched;
  const Image stretched = curvedReformat(v.view(), line, o);
  ASSERT_EQ(straightened.height, stretched.height);
  double worst = 0;
  for (size_t i = 0; i < stretched.values.size(); ++i)
    if (std::isfinite(stretched.values[i]))
      worst = std::max(worst, double(std::abs(stretched.values[i] - straightened.values[i])));
  EXPECT_LT(worst, 1e-2 * kLumen);

  o.rotationDeg = 90;
  const Image turned = curvedReformat(v.view(), line, o);
  const std::vector<CurveFrame> frames = curveFrames(line, o.pixelMm, 90);
  const Vec3 chord = core::normalized(line.back() - line.front());
  Vec3 d = frames.front().normal - core::dot(frames.front().normal, chord) * chord;
  d = core::normalized(d);
  EXPECT_LT(std::abs(d.y), 1e-9);  // in the vessel's plane
  const int skip = static_cast<int>(std::ceil(2 * kRadius / o.pixelMm));
  int rows = 0;
  for (int y = skip; y < turned.height - skip; ++y) {
    const double across = std::sqrt(1 - std::pow(core::dot(frames[y].tangent, d), 2));
    if (across < 0.5) continue;  // rows nearly along the vessel measure curvature, not the tube
    double l = 0, r = 0;
    ASSERT_TRUE(rowLumen(&turned.values[size_t(y) * turned.width], turned.width, 0.5 * kLumen, l, r)) << y;
    EXPECT_NEAR((r - l) * o.pixelMm, 2 * kRadius / across, 0.5 * v.finestMm() / across + 0.3) << "row " << y;
    ++rows;
  }
  EXPECT_GT(rows, 100);
}

TEST(CurvedReformat, RefusesBadCurvesAndOptions) {
  const TubeVolume& v = helixTube();
  const picking::Polyline good{{0, 0, 0}, {0, 0, 10}};
  EXPECT_THROW(curvedReformat(v.view(), {{0, 0, 0}}, {}), std::invalid_argument);
  EXPECT_THROW(curvedReformat(v.view(), {{1, 2, 3}, {1, 2, 3}}, {}), std::invalid_argument);
  EXPECT_THROW(curvedReformat(v.view(), {{0, 0, 0}, {0, NAN, 1}}, {}), std::invalid_argument);
  CprOptions o;
  o.widthMm = 0;
  EXPECT_THROW(curvedReformat(v.view(), good, o), std::invalid_argument);
  o = {};
  o.pixelMm = -1;
  EXPECT_THROW(curvedReformat(v.view(), good, o), std::invalid_argument);
  o = {};
  o.rotationDeg = INFINITY;
  EXPECT_THROW(curvedReformat(v.view(), good, o), std::invalid_argument);
  o = {};
  o.pixelMm = 1e-4;
  EXPECT_THROW(curvedReformat(v.view(), good, o), std::invalid_argument);  // 400 M pixels
  CprMode mode;
  EXPECT_FALSE(cprModeFromName("curved", mode));
  ASSERT_TRUE(cprModeFromName("stretched", mode));
  EXPECT_EQ(mode, CprMode::Stretched);
}

TEST(CurvedReformat, OutsideTheVolumeIsNaN) {
  const TubeVolume& v = helixTube();
  CprOptions o;
  o.widthMm = 400;
  o.pixelMm = 2;
  const Image img = curvedReformat(v.view(), {{0, 0, 0}, {0, 0, 10}}, o);
  EXPECT_TRUE(std::isnan(img.at(0, 0)));
  EXPECT_TRUE(std::isfinite(img.at(img.width / 2, 0)));
}

}  // namespace
