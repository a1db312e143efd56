// What the panes show on screen: orientation letters and image content for an oblique
// volume, and the demo anatomy in radiological convention. Saves a screenshot of every pane
// under build/tests/ui/ (look at them).
#include <QApplication>
#include <QColor>
#include <QTest>
#include <array>
#include <cmath>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "phantom/anatomy.h"
#include "tests/ui/mpr_test_support.h"
#include "ui/views/mpr_view.h"

namespace {

using mprtest::LinearField;
using core::Vec3;
using ui::MprView;
using render::PatientPlane;

constexpr PatientPlane kPlanes[3] = {PatientPlane::Axial, PatientPlane::Coronal, PatientPlane::Sagittal};
constexpr int kWidth = 360, kHeight = 320;

class MprOrientationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SIGHTLINE_REQUIRE_DISPLAY();
  }
  std::unique_ptr<MprView> shownView(PatientPlane plane) {
    bool exposed = false;
    auto view = mprtest::shownPane(plane, kWidth, kHeight, &exposed);
    EXPECT_TRUE(exposed);
    return view;
  }
};

bool insideGrid(const core::Grid& g, const Vec3& lps, double marginVoxels) {
  const Vec3 ijk = g.lpsToIndex(lps);
  for (int a = 0; a < 3; ++a)
    if (ijk[a] < marginVoxels || ijk[a] > g.dims[static_cast<size_t>(a)] - 1 - marginVoxels) return false;
  return true;
}

TEST_F(MprOrientationTest, LettersAndImageMatchTheDirectionMatrixOfAnObliqueVolume) {
  // Rotated 35 degrees about S and 20 about L: the acquisition axes are far from patient axes.
  const core::Mat3 d = mprtest::multiply(mprtest::rotation({0, 0, 1}, 35), mprtest::rotation({1, 0, 0}, 20));
  const core::Grid g = mprtest::geometry({64, 60, 56}, {1.0, 1.1, 1.2}, d, {10, -20, 30});
  const LinearField field{1000, {10, 20, 40}};
  const std::array<std::array<std::string, 4>, 3> expectedLetters{{
      {"R", "L", "A", "P"},  // axial: left, right, top, bottom
      {"R", "L", "S", "I"},  // coronal
      {"A", "P", "S", "I"},  // sagittal
  }};
  for (size_t p = 0; p < 3; ++p) {
    auto view = shownView(kPlanes[p]);
    const render::VtkVolume wrapped = mprtest::showVolume(*view, mprtest::fieldVolume(g, field));
    const double window = 3000, level = 1000;
    view->setWindowLevel(window, level);
    const QImage frame = mprtest::grabPane(*view);
    mprtest::saveScreenshot(frame, std::string("mpr_oblique_") + render::planeName(kPlanes[p]));
    EXPECT_EQ(view->orientationLabels(), expectedLetters[p]) << render::planeName(kPlanes[p]);

    vtkCamera* camera = view->renderer()->GetActiveCamera();
    const Vec3 crosshair = view->crosshair();
    const Vec3 centre = mprtest::pixelToLps(camera, kWidth, kHeight, {kWidth / 2, kHeight / 2}, crosshair);
    // Each edge's letter names the patient direction from the centre to that edge.
    const QPoint edges[4] = {{0, kHeight / 2}, {kWidth - 1, kHeight / 2}, {kWidth / 2, 0}, {kWidth / 2, kHeight - 1}};
    for (size_t e = 0; e < 4; ++e) {
      const Vec3 towardsEdge = mprtest::pixelToLps(camera, kWidth, kHeight, edges[e], crosshair) - centre;
      EXPECT_EQ(render::orientationLetters(towardsEdge), expectedLetters[p][e]);
    }
    // The pixels show the oblique volume's values at their LPS positions (away from the
    // crosshair lines and texts): a wrong direction matrix would show other values.
    int checked = 0;
    for (const QPoint& q : {QPoint(120, 110), QPoint(240, 110), QPoint(120, 210), QPoint(240, 210)}) {
      const Vec3 lps = mprtest::pixelToLps(camera, kWidth, kHeight, q, crosshair);
      if (!insideGrid(g, lps, 1)) continue;
      ++checked;
      EXPECT_NEAR(qGray(frame.pixel(q)), mprtest::expectedGrey(field.at(lps), window, level), 4)
          << render::planeName(kPlanes[p]) << " pixel " << q.x() << "," << q.y();
    }
    EXPECT_EQ(checked, 4) << "the test's sample pixels should lie inside the volume";

    // The crosshair: each line in the colour of the plane it cuts (axial red, coronal green,
    // sagittal yellow), and a gap at the centre that shows the image.
    const std::array<QColor, 3> lineColours[3] = {
        {QColor(110, 200, 110), QColor(237, 213, 90)},  // axial: horizontal coronal, vertical sagittal
        {QColor(241, 90, 90), QColor(237, 213, 90)},    // coronal: axial, sagittal
        {QColor(241, 90, 90), QColor(110, 200, 110)},   // sagittal: axial, coronal
    };
    const QPointF cross = mprtest::lpsToPixel(camera, kWidth, kHeight, crosshair);
    const int cx = static_cast<int>(std::lround(cross.x())), cy = static_cast<int>(std::lround(cross.y()));
    auto near = [&](int x, int y, const QColor& colour) {
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const QColor c = frame.pixelColor(x + dx, y + dy);
          if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) + std::abs(c.blue() - colour.blue()) < 30)
            return true;
        }
      return false;
    };
    EXPECT_TRUE(near(cx + 40, cy, lineColours[p][0])) << render::planeName(kPlanes[p]) << " horizontal line";
    EXPECT_TRUE(near(cx - 40, cy, lineColours[p][0])) << render::planeName(kPlanes[p]) << " horizontal line";
    EXPECT_TRUE(near(cx, cy + 40, lineColours[p][1])) << render::planeName(kPlanes[p]) << " vertical line";
    EXPECT_TRUE(near(cx, cy - 40, lineColours[p][1])) << render::planeName(kPlanes[p]) << " vertical line";
    const QColor centrePixel = frame.pixelColor(cx, cy);
    EXPECT_EQ(centrePixel.red(), centrePixel.green()) << "the centre of the cross shows the grey image";
    EXPECT_EQ(centrePixel.green(), centrePixel.blue());
  }
}

TEST_F(MprOrientationTest, DemoAnatomyShowsPatientRightOnScreenLeft) {
  // The demo abdomen on a coarse, obliquely acquired grid.
  const phantom::Phantom anatomy = phantom::demoAnatomy();
  core::Grid grid;
  grid.dims = {150, 150, 100};
  grid.spacingMm = {2.6, 2.6, 3.4};
  grid.direction = mprtest::multiply(mprtest::rotation({0, 0, 1}, 12), mprtest::rotation({1, 0, 0}, 8));
  const Vec3 half{0.5 * 2.6 * 149, 0.5 * 2.6 * 149, 0.5 * 3.4 * 99};
  grid.originLps = Vec3{0, 0, 20} - core::mul(grid.direction, half);
  phantom::VoxelizeOptions options;
  options.supersample = 2;
  const phantom::Voxels voxels = phantom::voxelize(anatomy, grid, options);
  auto volume = std::make_shared<io::Volume>();
  volume->modality = "CT";
  volume->type = core::VoxelType::Int16;
  volume->int16Voxels.assign(voxels.int16Voxels.begin(), voxels.int16Voxels.end());
  volume->grid = grid;

  const int liver = anatomy.find("liver"), spleen = anatomy.find("spleen");
  ASSERT_GE(liver, 0);
  ASSERT_GE(spleen, 0);
  const Vec3 liverPoint{-55, 0, 45};  // inside the liver ellipsoid, clear of the lesion
  ASSERT_EQ(anatomy.valueAt(liverPoint), anatomy.shapes[static_cast<size_t>(liver)].value);
  const Vec3 spleenPoint{95, 40, 60};
  ASSERT_EQ(anatomy.valueAt(spleenPoint), anatomy.shapes[static_cast<size_t>(spleen)].value);

  for (PatientPlane plane : kPlanes) {
    auto view = shownView(plane);
    const render::VtkVolume wrapped = mprtest::showVolume(*view, volume);
    view->setCrosshair(liverPoint);
    const QImage frame = mprtest::grabPane(*view);
    mprtest::saveScreenshot(frame, std::string("mpr_demo_") + render::planeName(plane));
    const render::WindowLevel wl = view->windowLevel();
    EXPECT_DOUBLE_EQ(wl.window, render::ctWindowLevelPresets()[3].windowLevel.window) << "CT opens in the abdomen preset";
    vtkCamera* camera = view->renderer()->GetActiveCamera();
    const QPointF liverPixel = mprtest::lpsToPixel(camera, kWidth, kHeight, liverPoint);
    if (plane != PatientPlane::Sagittal) {
      EXPECT_LT(liverPixel.x(), kWidth / 2.0) << "the liver (patient right) is on screen left";
      const QPointF spleenPixel = mprtest::lpsToPixel(camera, kWidth, kHeight, {95, 40, liverPoint.z});
      EXPECT_GT(spleenPixel.x(), kWidth / 2.0) << "the spleen (patient left) is on screen right";
    }
    // Beside the crosshair, the pixel shows the liver's HU through the abdomen window.
    const QPoint sample(static_cast<int>(std::lround(liverPixel.x())) + 7, static_cast<int>(std::lround(liverPixel.y())) + 7);
    const Vec3 sampleLps = mprtest::pixelToLps(camera, kWidth, kHeight, sample, liverPoint);
    ASSERT_EQ(anatomy.valueAt(sampleLps), anatomy.shapes[static_cast<size_t>(liver)].value);
    EXPECT_NEAR(qGray(frame.pixel(sample)), mprtest::expectedGrey(anatomy.valueAt(sampleLps), wl.window, wl.level), 4)
        << render::planeName(plane);
  }
}

}  // namespace
