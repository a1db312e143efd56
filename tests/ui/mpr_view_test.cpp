// The MPR pane as a real widget under Xvfb: the slice it shows, stepping, clicking, W/L,
// the cursor report, no volume and a volume swapped while showing.
#include <QApplication>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <cmath>
#include <vector>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>

#include "tests/ui/mpr_test_support.h"
#include "ui/views/mpr_view.h"

namespace {

using mprtest::LinearField;
using core::Vec3;
using ui::MprView;
using render::PatientPlane;

constexpr PatientPlane kPlanes[3] = {PatientPlane::Axial, PatientPlane::Coronal, PatientPlane::Sagittal};
constexpr int kWidth = 320, kHeight = 280;

// The screen axes the radiological convention prescribes, written out independently of ui/.
void expectedAxes(PatientPlane plane, Vec3& right, Vec3& up) {
  switch (plane) {
    case PatientPlane::Axial: right = {1, 0, 0}, up = {0, -1, 0}; return;
    case PatientPlane::Coronal: right = {1, 0, 0}, up = {0, 0, 1}; return;
    case PatientPlane::Sagittal: right = {0, 1, 0}, up = {0, 0, 1}; return;
  }
}

class MprViewTest : public ::testing::Test {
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

core::Grid plainGeometry() {
  return mprtest::geometry({40, 36, 24}, {0.8, 0.9, 2.5}, core::kIdentity3, {5, -8, 12});
}
core::Grid obliqueGeometry() {
  const core::Mat3 d = mprtest::multiply(mprtest::rotation({0, 0, 1}, 25), mprtest::rotation({1, 0, 0}, 20));
  return mprtest::geometry({44, 40, 36}, {1.0, 1.2, 1.5}, d, {5, -8, 12});
}
// Gantry tilt as shear: slices 2.5 mm apart along a k axis tilted 18.5 degrees towards P.
core::Grid tiltedGeometry() {
  const double t = 18.5 * M_PI / 180;
  return mprtest::geometry({40, 36, 20}, {0.8, 0.9, 2.5}, {1, 0, 0, 0, 1, std::sin(t), 0, 0, std::cos(t)}, {5, -8, 12});
}

// The slice image's pixel nearest lps (given in plane coordinates x = lps.right, y = lps.up),
// its LPS position computed from the expected axes, and the displayed value there.
struct SlicePixel {
  Vec3 lps;
  double value = 0;
  bool valid = false;
};
SlicePixel slicePixelAt(MprView& view, const Vec3& lps) {
  SlicePixel pixel;
  vtkImageData* image = view.sliceImage();
  if (!image) return pixel;
  Vec3 right, up;
  expectedAxes(view.plane(), right, up);
  double origin[3], spacing[3];
  int extent[6];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  image->GetExtent(extent);
  const int i = static_cast<int>(std::lround((dot(lps, right) - origin[0]) / spacing[0]));
  const int j = static_cast<int>(std::lround((dot(lps, up) - origin[1]) / spacing[1]));
  if (i < extent[0] || i > extent[1] || j < extent[2] || j > extent[3]) return pixel;
  const double x = origin[0] + i * spacing[0], y = origin[1] + j * spacing[1];
  pixel.lps = lps + (x - dot(lps, right)) * right + (y - dot(lps, up)) * up;
  pixel.value = image->GetScalarComponentAsDouble(i, j, 0, 0);
  pixel.valid = true;
  return pixel;
}

TEST_F(MprViewTest, SetCrosshairShowsTheSliceThroughThePoint) {
  const LinearField field;
  for (const core::Grid& g : {plainGeometry(), obliqueGeometry(), tiltedGeometry()}) {
    for (PatientPlane plane : kPlanes) {
      MprView view(plane);
      const auto volume = mprtest::fieldVolume(g, field);
      const render::VtkVolume wrapped = mprtest::showVolume(view, volume);
      for (const Vec3& p : {Vec3{5, -8, 12}, Vec3{9.3, -3.1, 7.7}, Vec3{1.2, -12.4, 18.9}}) {
        view.setCrosshair(p);
        EXPECT_DOUBLE_EQ(view.crosshair().z, p.z);
        const SlicePixel pixel = slicePixelAt(view, p);
        ASSERT_TRUE(pixel.valid);
        // Trilinear interpolation reproduces a linear field exactly (up to float precision).
        EXPECT_NEAR(pixel.value, field.at(pixel.lps), 0.05) << render::planeName(plane) << " at " << p.x << "," << p.y << "," << p.z;
      }
    }
  }
}

TEST_F(MprViewTest, WheelPageAndArrowKeysStepExactlyOneSlice) {
  const LinearField field;
  const double t = 18.5 * M_PI / 180;
  struct Case {
    core::Grid grid;
    PatientPlane plane;
    Vec3 stepLps;  // one slice, in the documented scroll direction (S, A, L)
  };
  const std::vector<Case> cases{
      {plainGeometry(), PatientPlane::Axial, {0, 0, 2.5}},
      {plainGeometry(), PatientPlane::Coronal, {0, -0.9, 0}},
      {plainGeometry(), PatientPlane::Sagittal, {0.8, 0, 0}},
      {tiltedGeometry(), PatientPlane::Axial, {0, 0, 2.5 * std::cos(t)}},  // the true slice distance
  };
  for (const Case& c : cases) {
    auto view = shownView(c.plane);
    const render::VtkVolume wrapped = mprtest::showVolume(*view, mprtest::fieldVolume(c.grid, field));
    std::vector<Vec3> emitted;
    QObject::connect(view.get(), &MprView::sliceChanged, [&](const Vec3& p) { emitted.push_back(p); });
    const Vec3 start = view->crosshair();
    const QPoint centre(kWidth / 2, kHeight / 2);
    auto expectAt = [&](int slices, const char* what) {
      const Vec3 expected = start + static_cast<double>(slices) * c.stepLps;
      const Vec3 actual = view->crosshair();
      EXPECT_NEAR(actual.x, expected.x, 1e-9) << what;
      EXPECT_NEAR(actual.y, expected.y, 1e-9) << what;
      EXPECT_NEAR(actual.z, expected.z, 1e-9) << what;
      ASSERT_FALSE(emitted.empty()) << what;
      EXPECT_NEAR(norm(emitted.back() - actual), 0, 1e-12) << what;
      // The image follows: the value under the crosshair is the field there.
      const SlicePixel pixel = slicePixelAt(*view, actual);
      ASSERT_TRUE(pixel.valid);
      EXPECT_NEAR(pixel.value, field.at(pixel.lps), 0.05) << what;
    };
    mprtest::sendWheel(*view, centre, 120);
    expectAt(1, "wheel forward");
    mprtest::sendWheel(*view, centre, -120);
    expectAt(0, "wheel back");
    mprtest::sendWheel(*view, centre, 60);  // half a notch (touchpad): nothing yet
    EXPECT_EQ(emitted.size(), 2u);
    mprtest::sendWheel(*view, centre, 60);
    expectAt(1, "two half notches");
    mprtest::sendKey(*view, Qt::Key_PageUp);
    expectAt(2, "PageUp");
    mprtest::sendKey(*view, Qt::Key_PageDown);
    expectAt(1, "PageDown");
    mprtest::sendKey(*view, Qt::Key_Down);
    expectAt(0, "Down");
    mprtest::sendKey(*view, Qt::Key_Up);
    expectAt(1, "Up");
    // Scrolling stops at the volume's last slice instead of leaving it.
    for (int i = 0; i < 200; ++i) mprtest::sendKey(*view, Qt::Key_PageUp);
    const Vec3 index = c.grid.lpsToIndex(view->crosshair());
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(index[a], -0.5 - 1e-9);
      EXPECT_LE(index[a], c.grid.dims[static_cast<size_t>(a)] - 0.5 + 1e-9);
    }
  }
}

TEST_F(MprViewTest, ClickAndShiftMoveSetTheCrosshairToThePointUnderTheMouse) {
  const LinearField field;
  for (PatientPlane plane : kPlanes) {
    auto view = shownView(plane);
    const render::VtkVolume wrapped = mprtest::showVolume(*view, mprtest::fieldVolume(obliqueGeometry(), field));
    std::vector<Vec3> moved;
    QObject::connect(view.get(), &MprView::crosshairMoved, [&](const Vec3& p) { moved.push_back(p); });
    // Zoom in (right-drag up) and pan (middle-drag) first: the click must still land.
    mprtest::grabPane(*view);
    const double scaleBefore = view->renderer()->GetActiveCamera()->GetParallelScale();
    mprtest::sendMouse(*view, QEvent::MouseButtonPress, {150, 150}, Qt::RightButton, Qt::RightButton);
    mprtest::sendMouse(*view, QEvent::MouseMove, {150, 110}, Qt::NoButton, Qt::RightButton);
    mprtest::sendMouse(*view, QEvent::MouseButtonRelease, {150, 110}, Qt::RightButton, Qt::NoButton);
    mprtest::grabPane(*view);
    EXPECT_LT(view->renderer()->GetActiveCamera()->GetParallelScale(), scaleBefore) << "right-drag up zooms in";
    mprtest::sendMouse(*view, QEvent::MouseButtonPress, {150, 150}, Qt::MiddleButton, Qt::MiddleButton);
    mprtest::sendMouse(*view, QEvent::MouseMove, {170, 140}, Qt::NoButton, Qt::MiddleButton);
    mprtest::sendMouse(*view, QEvent::MouseButtonRelease, {170, 140}, Qt::MiddleButton, Qt::NoButton);
    EXPECT_TRUE(moved.empty()) << "zoom and pan leave the crosshair";
    mprtest::grabPane(*view);

    const Vec3 before = view->crosshair();
    vtkCamera* camera = view->renderer()->GetActiveCamera();
    const QPoint click(230, 70);
    const Vec3 expected = mprtest::pixelToLps(camera, kWidth, kHeight, click, before);
    QTest::mouseClick(view->vtkWidget(), Qt::LeftButton, Qt::NoModifier, click);
    ASSERT_EQ(moved.size(), 1u) << render::planeName(plane);
    EXPECT_NEAR(norm(moved.back() - expected), 0, 1e-6) << render::planeName(plane);
    EXPECT_NEAR(norm(view->crosshair() - expected), 0, 1e-6);
    // Radiological convention, seen on screen: right of and above the centre pixel.
    Vec3 right, up;
    expectedAxes(plane, right, up);
    const Vec3 centre = mprtest::pixelToLps(camera, kWidth, kHeight, {kWidth / 2, kHeight / 2}, before);
    EXPECT_GT(dot(expected - centre, right), 0);
    EXPECT_GT(dot(expected - centre, up), 0);
    // The slice did not move: the click is in the plane.
    EXPECT_NEAR(dot(expected - before, cross(right, up)), 0, 1e-9);

    // Shift+move drags the crosshair along without a button.
    const QPoint hover(90, 200);
    mprtest::sendMouse(*view, QEvent::MouseMove, hover, Qt::NoButton, Qt::NoButton, Qt::ShiftModifier);
    ASSERT_EQ(moved.size(), 2u);
    EXPECT_NEAR(norm(moved.back() - mprtest::pixelToLps(camera, kWidth, kHeight, hover, before)), 0, 1e-6);
    // A plain move does not.
    mprtest::sendMouse(*view, QEvent::MouseMove, {100, 100}, Qt::NoButton, Qt::NoButton);
    EXPECT_EQ(moved.size(), 2u);
    // Ctrl+wheel zooms (forward = in) and leaves the slice where it is.
    const double scaleZoomed = camera->GetParallelScale();
    mprtest::sendWheel(*view, {100, 100}, 120, Qt::ControlModifier);
    mprtest::grabPane(*view);
    EXPECT_NEAR(camera->GetParallelScale(), scaleZoomed / 1.1, 1e-9);
    EXPECT_EQ(moved.size(), 2u);
    // R resets zoom and pan: the camera is the one of the first frame again.
    mprtest::sendKey(*view, Qt::Key_R);
    mprtest::grabPane(*view);
    EXPECT_NEAR(view->renderer()->GetActiveCamera()->GetParallelScale(), scaleBefore, 1e-9);
  }
}

TEST_F(MprViewTest, LeftDragWindowsRightwardsAndLevelsUpwards) {
  auto view = shownView(PatientPlane::Axial);
  const render::VtkVolume wrapped = mprtest::showVolume(*view, mprtest::fieldVolume(plainGeometry(), LinearField{}));
  std::vector<render::WindowLevel> changes;
  QObject::connect(view.get(), &MprView::windowLevelChanged,
                   [&](double w, double l) { changes.push_back({w, l}); });
  std::vector<Vec3> moved;
  QObject::connect(view.get(), &MprView::crosshairMoved, [&](const Vec3& p) { moved.push_back(p); });
  view->setWindowLevel(600, 1000);
  auto meanGrey = [&] {
    const QImage frame = mprtest::grabPane(*view);
    double sum = 0;
    for (int y = 60; y < 220; ++y)
      for (int x = 80; x < 240; ++x) sum += qGray(frame.pixel(x, y));
    return sum / (160.0 * 160.0);
  };
  const double greyBefore = meanGrey();

  const QPoint start(160, 140);
  mprtest::sendMouse(*view, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
  mprtest::sendMouse(*view, QEvent::MouseMove, start + QPoint(60, 0), Qt::NoButton, Qt::LeftButton);
  ASSERT_FALSE(changes.empty());
  EXPECT_GT(changes.back().window, 600) << "drag right widens the window";
  EXPECT_DOUBLE_EQ(changes.back().level, 1000);
  const double widened = changes.back().window;
  mprtest::sendMouse(*view, QEvent::MouseMove, start + QPoint(60, -40), Qt::NoButton, Qt::LeftButton);
  EXPECT_DOUBLE_EQ(changes.back().window, widened);
  EXPECT_GT(changes.back().level, 1000) << "drag up raises the level";
  mprtest::sendMouse(*view, QEvent::MouseButtonRelease, start + QPoint(60, -40), Qt::LeftButton, Qt::NoButton);
  EXPECT_TRUE(moved.empty()) << "a drag is not a click";
  EXPECT_DOUBLE_EQ(view->windowLevel().window, changes.back().window);
  EXPECT_DOUBLE_EQ(view->windowLevel().level, changes.back().level);
  // A higher level darkens the image.
  view->setWindowLevel(600, 1300);
  EXPECT_LT(meanGrey(), greyBefore - 20);

  // Presets 1..4 (brain, bone, lung, abdomen), 0 the default.
  const auto& presets = render::ctWindowLevelPresets();
  const int keys[4] = {Qt::Key_1, Qt::Key_2, Qt::Key_3, Qt::Key_4};
  for (size_t i = 0; i < 4; ++i) {
    mprtest::sendKey(*view, keys[i]);
    EXPECT_DOUBLE_EQ(view->windowLevel().window, presets[i].windowLevel.window) << presets[i].name;
    EXPECT_DOUBLE_EQ(view->windowLevel().level, presets[i].windowLevel.level) << presets[i].name;
  }
  mprtest::sendKey(*view, Qt::Key_0);
  const render::WindowLevel data = render::defaultWindowLevel(*wrapped.volume);
  EXPECT_DOUBLE_EQ(view->windowLevel().window, data.window);
  EXPECT_DOUBLE_EQ(view->windowLevel().level, data.level);
}

TEST_F(MprViewTest, CursorReportsPositionVoxelAndValue) {
  const LinearField field;
  auto view = shownView(PatientPlane::Coronal);
  const core::Grid g = obliqueGeometry();
  const render::VtkVolume wrapped = mprtest::showVolume(*view, mprtest::fieldVolume(g, field));
  struct Report {
    Vec3 lps;
    bool inside;
    std::array<int, 3> ijk;
    double value;
  };
  std::vector<Report> reports;
  QObject::connect(view.get(), &MprView::cursorMoved, [&](const Vec3& p, bool inside, std::array<int, 3> ijk, double v) {
    reports.push_back({p, inside, ijk, v});
  });
  mprtest::grabPane(*view);
  vtkCamera* camera = view->renderer()->GetActiveCamera();
  const QPoint inside(175, 150);
  mprtest::sendMouse(*view, QEvent::MouseMove, inside, Qt::NoButton, Qt::NoButton);
  ASSERT_EQ(reports.size(), 1u);
  const Vec3 expected = mprtest::pixelToLps(camera, kWidth, kHeight, inside, view->crosshair());
  EXPECT_NEAR(norm(reports[0].lps - expected), 0, 1e-6);
  ASSERT_TRUE(reports[0].inside);
  // The reported voxel is the nearest one, and its value is the field at that voxel's centre.
  const std::array<int, 3> ijk = reports[0].ijk;
  const Vec3 voxelLps = Vec3{g.originLps[0], g.originLps[1], g.originLps[2]} +
                        core::mul(g.direction, {g.spacingMm[0] * ijk[0], g.spacingMm[1] * ijk[1], g.spacingMm[2] * ijk[2]});
  EXPECT_NEAR(reports[0].value, field.at(voxelLps), 0.01);
  const Vec3 offset = voxelLps - expected;  // within half a voxel along each voxel axis
  for (int a = 0; a < 3; ++a) {
    const Vec3 axis{g.direction[static_cast<size_t>(a)], g.direction[static_cast<size_t>(3 + a)], g.direction[static_cast<size_t>(6 + a)]};
    EXPECT_LE(std::abs(dot(offset, axis)), 0.5 * g.spacingMm[static_cast<size_t>(a)] + 1e-9);
  }
  // The top-left corner of the pane is outside this small volume.
  mprtest::sendMouse(*view, QEvent::MouseMove, {2, 2}, Qt::NoButton, Qt::NoButton);
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_FALSE(reports[1].inside);
}

TEST_F(MprViewTest, NoVolumeIsBlankAndAVolumeCanBeSwappedWhileShowing) {
  auto view = shownView(PatientPlane::Axial);
  int emittedCount = 0;
  QObject::connect(view.get(), &MprView::crosshairMoved, [&] { ++emittedCount; });
  QObject::connect(view.get(), &MprView::sliceChanged, [&] { ++emittedCount; });
  QObject::connect(view.get(), &MprView::windowLevelChanged, [&] { ++emittedCount; });
  QObject::connect(view.get(), &MprView::cursorMoved, [&] { ++emittedCount; });
  auto pokeAll = [&] {
    mprtest::sendWheel(*view, {100, 100}, 120);
    mprtest::sendKey(*view, Qt::Key_PageUp);
    mprtest::sendKey(*view, Qt::Key_2);
    QTest::mouseClick(view->vtkWidget(), Qt::LeftButton, Qt::NoModifier, {120, 120});
    mprtest::sendMouse(*view, QEvent::MouseButtonPress, {100, 100}, Qt::LeftButton, Qt::LeftButton);
    mprtest::sendMouse(*view, QEvent::MouseMove, {150, 130}, Qt::NoButton, Qt::LeftButton);
    mprtest::sendMouse(*view, QEvent::MouseButtonRelease, {150, 130}, Qt::LeftButton, Qt::NoButton);
  };
  EXPECT_EQ(view->sliceImage(), nullptr);
  pokeAll();
  EXPECT_EQ(emittedCount, 0);
  const QImage blank = mprtest::grabPane(*view);
  EXPECT_EQ(qGray(blank.pixel(kWidth / 2, kHeight / 2)), 0);
  mprtest::saveScreenshot(blank, "mpr_no_volume");

  const LinearField field;
  const render::VtkVolume first = mprtest::showVolume(*view, mprtest::fieldVolume(plainGeometry(), field));
  mprtest::grabPane(*view);
  // A different volume replaces it: the crosshair goes to its centre and the slice is its own.
  const Vec3 centre{-40, 30, -60};
  const core::Grid other = mprtest::geometry({20, 30, 16}, {2, 2, 3}, mprtest::rotation({0, 1, 0}, 30), centre);
  const LinearField otherField{-500, {-3, 7, 2}};
  {
    const render::VtkVolume second = mprtest::showVolume(*view, mprtest::fieldVolume(other, otherField));
  }  // the pane alone keeps the second volume alive
  EXPECT_NEAR(norm(view->crosshair() - centre), 0, 1e-9);
  const SlicePixel pixel = slicePixelAt(*view, centre);
  ASSERT_TRUE(pixel.valid);
  EXPECT_NEAR(pixel.value, otherField.at(pixel.lps), 0.05);
  const QImage swapped = mprtest::grabPane(*view);
  mprtest::saveScreenshot(swapped, "mpr_swapped_volume");

  // A single image (one slice): shown, and there is nowhere to scroll.
  const LinearField flatField{200, {1, 2, 0}};
  const render::VtkVolume single =
      mprtest::showVolume(*view, mprtest::fieldVolume(mprtest::geometry({30, 20, 1}, {1, 1, 5}, core::kIdentity3, {0, 0, 7}), flatField));
  const Vec3 only = view->crosshair();
  EXPECT_NEAR(only.z, 7, 1e-9);
  emittedCount = 0;
  mprtest::sendKey(*view, Qt::Key_PageUp);
  mprtest::sendWheel(*view, {100, 100}, -120);
  EXPECT_EQ(emittedCount, 0);
  EXPECT_NEAR(norm(view->crosshair() - only), 0, 1e-12);
  const SlicePixel flat = slicePixelAt(*view, only + Vec3{3, 2, 0});
  ASSERT_TRUE(flat.valid);
  EXPECT_NEAR(flat.value, flatField.at(flat.lps), 0.05);
  mprtest::grabPane(*view);

  view->clearVolume();
  EXPECT_EQ(view->sliceImage(), nullptr);
  emittedCount = 0;
  pokeAll();
  EXPECT_EQ(emittedCount, 0);
  EXPECT_EQ(qGray(mprtest::grabPane(*view).pixel(kWidth / 2, kHeight / 2)), 0);
}

TEST_F(MprViewTest, SliceTextNumbersTheSliceAndNamesThePositionsSide) {
  // plainGeometry: voxel centres from (-10.6, -23.75, -16.75), spacing (0.8, 0.9, 2.5), 40x36x24.
  struct Case {
    PatientPlane plane;
    Vec3 crosshair;
    const char* text;
  };
  const Case cases[] = {
      {PatientPlane::Axial, {5, -8, -9.0}, "Slice 4/24, 2.5 mm thick\nI 9.0 mm"},       // k = 3.1
      {PatientPlane::Axial, {5, -8, 20.5}, "Slice 16/24, 2.5 mm thick\nS 20.5 mm"},     // k = 14.9
      {PatientPlane::Coronal, {5, -20, 12}, "Slice 5/36, 0.9 mm thick\nA 20.0 mm"},     // j = 4.17
      {PatientPlane::Sagittal, {2.0, -8, 12}, "Slice 17/40, 0.8 mm thick\nL 2.0 mm"},   // i = 15.75
      {PatientPlane::Sagittal, {-3.5, -8, 12}, "Slice 10/40, 0.8 mm thick\nR 3.5 mm"},  // i = 8.875
      {PatientPlane::Axial, {5, -8, 45}, "Outside (24 slices)\nS 45.0 mm"},  // k = 24.7
  };
  for (const Case& c : cases) {
    MprView view(c.plane);
    const render::VtkVolume wrapped = mprtest::showVolume(view, mprtest::fieldVolume(plainGeometry(), LinearField{}));
    view.setCrosshair(c.crosshair);
    EXPECT_EQ(view.sliceText(), c.text);
  }
}

TEST_F(MprViewTest, DoubleClickAsksToMaximise) {
  auto view = shownView(PatientPlane::Sagittal);
  int toggles = 0;
  QObject::connect(view.get(), &MprView::maximiseToggled, [&] { ++toggles; });
  QTest::mouseDClick(view->vtkWidget(), Qt::LeftButton, Qt::NoModifier, {100, 100});
  EXPECT_EQ(toggles, 1);
}

}  // namespace
