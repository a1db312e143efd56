// Transfer-function files in the workstation: a loaded file changes what the 3D view picks
// exactly as picking::pick and sightline-cli pick --tf compute it with that TF; a TF saved
// after an editor change reloads equal; a bad file shows the error dialog and keeps the TF
// in use; the executable's --tf option.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <cstdio>
#include <cstdlib>

#include "picking/pick.h"
#include "tests/support/cli_run.h"
#include "tests/ui/workstation_fixture.h"
#include "ui/rendering/rendering_panel.h"
#include "ui/rendering/tf_editor.h"
#include "ui/rendering/tf_file.h"

namespace wstest {
namespace {

using core::Vec3;
using P2 = std::vector<std::array<double, 2>>;

// Opaque from 200 HU on, and only where the value changes (gradient opacity): the sphere's
// shell. The faint TF the fixture opens with picks the middle of the chord instead.
const char* kShellJson = R"({"name": "test-shell",
  "scalar_opacity": [[-1000, 0], [0, 0], [200, 0.5], [3000, 0.5]],
  "color": [[-1000, 1, 1, 1], [3000, 1, 0.5, 0]],
  "gradient_opacity": [[0, 0], [100, 1]],
  "opacity_unit_distance": 1.0,
  "sample_distance": 0.6,
  "shade": false})";

// The same TF as kShellJson, spelled out independently of the reader.
picking::TransferFunction shellTf() {
  picking::TransferFunction tf;
  tf.name = "test-shell";
  tf.scalarOpacity.points = {{-1000, 0}, {0, 0}, {200, 0.5}, {3000, 0.5}};
  tf.color = {{-1000, 1, 1, 1}, {3000, 1, 0.5, 0}};
  tf.gradientOpacity.points = {{0, 0}, {100, 1}};
  tf.opacityUnitDistanceMm = 1.0;
  tf.sampleDistanceMm = 0.6;
  return tf;
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.path() + "/" + name;
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::WriteOnly)) << path.toStdString();
  f.write(text);
  return path;
}

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

Vec3 jsonVec(const QJsonObject& o, const char* key) {
  const QJsonArray a = o.value(key).toArray();
  return {a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble()};
}

QMessageBox* visibleTfErrorDialog(QWidget& window) {
  for (QMessageBox* box : window.findChildren<QMessageBox*>("tfErrorDialog"))
    if (box->isVisible()) return box;
  return nullptr;
}

using TfFileTest = WorkstationTest;

QAction* actionNamed(QWidget& window, const QString& text) {
  for (QAction* a : window.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

TEST_F(TfFileTest, FileMenuAndRenderingDockOfferOpenAndSaveOnceAStudyIsOpen) {
  QAction* open = actionNamed(*window, "Open &Transfer Function...");
  QAction* save = actionNamed(*window, "Save Transfer F&unction...");
  ASSERT_NE(open, nullptr);
  ASSERT_NE(save, nullptr);
  EXPECT_FALSE(open->isEnabled()) << "nothing to apply a TF to yet";
  EXPECT_FALSE(save->isEnabled());
  int dockButtons = 0;
  for (QToolButton* b : window->findChildren<QToolButton*>())
    if (b->defaultAction() == open || b->defaultAction() == save) ++dockButtons;
  EXPECT_EQ(dockButtons, 2);
  openSphereSeries();
  EXPECT_TRUE(open->isEnabled());
  EXPECT_TRUE(save->isEnabled());
}

TEST_F(TfFileTest, LoadedFilePicksAsPickingAndTheCliComputeWithThatTf) {
  // Gradient opacity is drawn (and picked) by the GPU ray caster only (issue 24): pinned, so
  // that Auto on software OpenGL does not refuse it; the CPU path's refusal is tested below.
  ui::setRendererChoice(render::RendererChoice::Gpu);
  struct Restore {
    ~Restore() { ui::setRendererChoice(render::RendererChoice::Auto); }
  } restore;
  openSphereSeries();
  QTemporaryDir dir;
  const QString path = writeFile(dir, "shell.json", kShellJson);
  ASSERT_TRUE(window->openTransferFunction(path));
  ASSERT_EQ(visibleTfErrorDialog(*window), nullptr);

  // The one scene now holds the file's TF, its sample distance and gradient opacity.
  const picking::Scene& scene = window->series()->scene;
  EXPECT_TRUE(ui::sameTransferFunction(scene.tf, shellTf()));
  EXPECT_EQ(scene.sampleDistanceMm, 0.6);
  EXPECT_TRUE(scene.gradientOpacity);
  EXPECT_EQ(window->findChild<QComboBox*>("presetBox")->currentText(), "Custom: test-shell");
  EXPECT_TRUE(window->findChild<QComboBox*>("qualityBox")->currentText().contains("0.6 mm"));

  const QPoint at = dvrCentre() + QPoint(20, -15);
  click(at);
  ASSERT_TRUE(window->lastPick().has_value());
  const picking::PickResult& gui = window->lastPick()->result;
  ASSERT_TRUE(gui.hit) << window->pickStatusText().toStdString();
  const picking::Ray ray = window->lastPick()->ray;
  const picking::Ray camera = cameraRay(*window->dvrView(), at);
  ASSERT_LT(core::norm(ray.originLps - camera.originLps), 1e-6);
  ASSERT_LT(core::norm(core::normalized(ray.direction) - core::normalized(camera.direction)), 1e-9);

  // Analytic: the shell TF picks at the sphere's surface, not the middle of the chord.
  EXPECT_LT(core::norm(gui.positionLps - sphereEntry(ray)), 3.0);
  EXPECT_GT(core::norm(gui.positionLps - nearestToCentre(ray)), 10.0);

  // picking::pick on a scene built here from the volume and the TF spelled out above.
  picking::Scene direct;
  direct.volume = window->series()->data.volume->view();
  direct.tf = shellTf();
  direct.sampleDistanceMm = 0.6;
  direct.gradientOpacity = true;
  const picking::PickResult expected = picking::pick(direct, ray);
  ASSERT_TRUE(expected.hit);
  EXPECT_LT(core::norm(gui.positionLps - expected.positionLps), 1e-9);
  EXPECT_EQ(gui.jump, expected.jump);

  // sightline-cli on the same series, ray and file.
  std::vector<std::string> args{"pick", sphereSeriesFolder().toStdString(), "--ray"};
  for (int c = 0; c < 3; ++c) args.push_back(number(ray.originLps[c]));
  for (int c = 0; c < 3; ++c) args.push_back(number(ray.direction[c]));
  for (const char* a : {"--tf", "", "--renderer", "gpu", "--json"}) args.push_back(*a ? a : path.toStdString());
  const testsupport::ProcessResult cli = testsupport::runCli(args);
  ASSERT_TRUE(testsupport::exitedInTime(cli));
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(cli.out)).object();
  ASSERT_TRUE(o.value("hit").toBool()) << cli.out;
  EXPECT_LT(core::norm(jsonVec(o, "position") - gui.positionLps), 1e-6) << cli.out;
  saveArtifact("tf_file_shell_pick");
}

// Issue 24: on the CPU ray caster the file's gradient opacity is refused for the renderer and
// the picker alike (the scene has it off), and the GPU ray caster takes it back.
TEST_F(TfFileTest, CpuRayCasterRefusesTheFilesGradientOpacity) {
  ui::setRendererChoice(render::RendererChoice::Cpu);
  struct Restore {
    ~Restore() { ui::setRendererChoice(render::RendererChoice::Auto); }
  } restore;
  openSphereSeries();
  QTemporaryDir dir;
  ASSERT_TRUE(window->openTransferFunction(writeFile(dir, "shell.json", kShellJson)));
  const picking::Scene& scene = window->series()->scene;
  EXPECT_EQ(scene.renderer, picking::Renderer::Cpu);
  EXPECT_FALSE(scene.gradientOpacity);
  EXPECT_FALSE(scene.tf.gradientOpacity.points.empty());  // kept for the GPU ray caster
  EXPECT_TRUE(picking::refusedEffects(scene).empty());
  click(dvrCentre() + QPoint(20, -15));  // the picker takes the scene as drawn
  ASSERT_TRUE(window->lastPick().has_value());
  auto* box = window->findChild<QComboBox*>("rendererBox");
  ASSERT_NE(box, nullptr);
  box->setCurrentIndex(1);  // GPU ray caster
  EXPECT_EQ(window->series()->scene.renderer, picking::Renderer::Gpu);
  EXPECT_TRUE(window->series()->scene.gradientOpacity);
}

TEST_F(TfFileTest, TfSavedAfterAnEditorChangeReloadsEqual) {
  openSphereSeries();
  window->setPreset("ct-soft-tissue");
  const size_t presetPoints = picking::preset("ct-soft-tissue").scalarOpacity.points.size();
  auto* editor = window->findChild<ui::TfEditor*>();
  ASSERT_NE(editor, nullptr);
  // A double-click in the plot's free middle adds an opacity point.
  QTest::mouseDClick(editor, Qt::LeftButton, Qt::NoModifier, QPoint(editor->width() / 2, editor->height() / 3));
  QApplication::processEvents();
  const picking::TransferFunction edited = window->series()->scene.tf;
  ASSERT_EQ(edited.scalarOpacity.points.size(), presetPoints + 1) << "the double-click added no point";
  EXPECT_EQ(editor->opacity().points, edited.scalarOpacity.points);
  EXPECT_EQ(window->findChild<QComboBox*>("presetBox")->currentText(), "Custom: ct-soft-tissue");

  QTemporaryDir dir;
  const QString path = dir.path() + "/edited.json";
  QString error;
  ASSERT_TRUE(window->saveTransferFunction(path, &error)) << error.toStdString();
  // Normal quality is sightline-cli's default, so the file does not pin a sample distance.
  EXPECT_TRUE(ui::sameTransferFunction(ui::readTransferFunctionFile(path.toStdString()), edited));

  window->setPreset("ct-bone");
  ASSERT_FALSE(ui::sameTransferFunction(window->series()->scene.tf, edited));
  ASSERT_TRUE(window->openTransferFunction(path));
  EXPECT_TRUE(ui::sameTransferFunction(window->series()->scene.tf, edited));
  EXPECT_EQ(editor->opacity().points, edited.scalarOpacity.points);
  EXPECT_EQ(window->findChild<QComboBox*>("presetBox")->currentText(), "Custom: ct-soft-tissue");
}

TEST_F(TfFileTest, QualityOtherThanNormalIsSavedAsTheSampleDistance) {
  openSphereSeries();
  auto* quality = window->findChild<QComboBox*>("qualityBox");
  quality->setCurrentIndex(2);  // High: half the smallest spacing, 1.5 mm here
  ASSERT_EQ(window->series()->scene.sampleDistanceMm, 0.75);
  QTemporaryDir dir;
  const QString path = dir.path() + "/high.json";
  QString error;
  ASSERT_TRUE(window->saveTransferFunction(path, &error)) << error.toStdString();
  EXPECT_EQ(ui::readTransferFunctionFile(path.toStdString()).sampleDistanceMm, 0.75);
  quality->setCurrentIndex(1);
  ASSERT_EQ(window->series()->scene.sampleDistanceMm, 1.5);
  ASSERT_TRUE(window->openTransferFunction(path));
  EXPECT_EQ(window->series()->scene.sampleDistanceMm, 0.75);
  EXPECT_EQ(quality->currentIndex(), 2) << "0.75 mm is this study's High quality";
}

TEST_F(TfFileTest, BadFileShowsTheDialogAndKeepsTheTfInUse) {
  openSphereSeries();
  window->setPreset("ct-bone");
  const picking::TransferFunction before = window->series()->scene.tf;
  const double sampleBefore = window->series()->scene.sampleDistanceMm;
  QTemporaryDir dir;
  struct Case {
    const char* name;
    const char* json;  // nullptr: the file does not exist
    const char* problem;
  };
  const Case cases[] = {
      {"missing.json", nullptr, "does not exist"},
      {"not-json.json", "this is not JSON", "invalid JSON"},
      {"wrong-field.json", R"({"scalar_opacity": "ramp"})", "'scalar_opacity' must be an array of points"},
      {"no-points.json", R"({"scalar_opacity": [], "sample_distance": 0.25})", "'scalar_opacity' is empty"},
      {"non-monotonic.json", R"({"scalar_opacity": [[0, 0], [500, 1], [400, 0.5]], "sample_distance": 0.25})",
       "increasing values"},
      {"nan.json", R"({"scalar_opacity": [[0, 0], [500, NaN]]})", "invalid JSON"},
      {"typo.json", R"({"scalar_opacity": [[0, 0], [500, 1]], "shading": true})", "unknown key 'shading'"},
  };
  for (const Case& c : cases) {
    const QString path = c.json ? writeFile(dir, c.name, c.json) : dir.path() + "/" + c.name;
    EXPECT_FALSE(window->openTransferFunction(path)) << c.name;
    QMessageBox* box = visibleTfErrorDialog(*window);
    ASSERT_NE(box, nullptr) << c.name << ": no error dialog";
    EXPECT_TRUE(box->text().contains(path)) << box->text().toStdString();
    EXPECT_TRUE(box->text().contains(c.problem)) << box->text().toStdString();
    EXPECT_TRUE(ui::sameTransferFunction(window->series()->scene.tf, before)) << c.name << " changed the TF";
    EXPECT_EQ(window->series()->scene.sampleDistanceMm, sampleBefore) << c.name;
    EXPECT_EQ(window->findChild<QComboBox*>("presetBox")->currentText(), "ct-bone") << c.name;
    box->close();
    ASSERT_TRUE(waitFor([&] { return visibleTfErrorDialog(*window) == nullptr; }, 5000));
  }
}

// ---- the executable ----------------------------------------------------------------------

const std::string kSightline = std::string(SIGHTLINE_BINARY_DIR) + "/app/sightline";

bool hasErrorLine(const std::string& err, const std::string& text) {
  for (const std::string& line : testsupport::linesStartingWith(err, "error: "))
    if (line.find(text) != std::string::npos) return true;
  return false;
}

TEST(SightlineTfOption, TheDemoPicksThroughTheFilesTf) {
  SIGHTLINE_REQUIRE_DISPLAY();
  QTemporaryDir dir;
  // (300, 280) lands on a vertebra of the demo in the default window (the 3D view beside the
  // docks). Nothing opaque: the same click finds nothing.
  const QString clear = writeFile(dir, "clear.json", R"({"name": "clear", "scalar_opacity": [[-1000, 0], [3000, 0]]})");
  const QString bone = writeFile(dir, "bone.json", R"({"name": "bone", "scalar_opacity": [[-1000, 0], [250, 0], [400, 0.8]]})");
  const QString png = dir.path() + "/shot.png";
  const testsupport::ProcessLimits limits{240};
  const auto run = [&](const QString& tf) {
    return testsupport::runProcess({kSightline, "--tf", tf.toStdString(), "--screenshot", png.toStdString(), "--pick", "300", "280"}, limits);
  };
  const testsupport::ProcessResult hit = run(bone);
  ASSERT_TRUE(testsupport::exitedInTime(hit));
  ASSERT_EQ(hit.exitCode, 0) << hit.err;
  EXPECT_NE(hit.out.find("wysiwyp centre at"), std::string::npos) << hit.out;
  const testsupport::ProcessResult miss = run(clear);
  ASSERT_TRUE(testsupport::exitedInTime(miss));
  ASSERT_EQ(miss.exitCode, 0) << miss.err;
  EXPECT_NE(miss.out.find("nothing visible along this ray"), std::string::npos) << miss.out;
  EXPECT_FALSE(QImage(png).isNull());
}

TEST(SightlineTfOption, BadFileOrTwoTfsEndWithAnError) {
  QTemporaryDir dir;
  const QString bad = writeFile(dir, "bad.json", R"({"scalar_opacity": [[0, 0], [10, 2]]})");
  const QString png = dir.path() + "/never.png";
  const testsupport::ProcessResult r =
      testsupport::runProcess({kSightline, "--tf", bad.toStdString(), "--screenshot", png.toStdString()});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(hasErrorLine(r.err, bad.toStdString() + ": 'scalar_opacity' values must lie in [0, 1]")) << r.err;
  EXPECT_FALSE(QFileInfo::exists(png));
  const testsupport::ProcessResult missing =
      testsupport::runProcess({kSightline, "--tf", (dir.path() + "/none.json").toStdString()});
  ASSERT_TRUE(testsupport::exitedInTime(missing));
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(hasErrorLine(missing.err, "none.json: does not exist")) << missing.err;
  const QString ok = writeFile(dir, "ok.json", R"({"scalar_opacity": [[0, 0], [10, 1]]})");
  const testsupport::ProcessResult both =
      testsupport::runProcess({kSightline, "--tf", ok.toStdString(), "--preset", "ct-bone"});
  ASSERT_TRUE(testsupport::exitedInTime(both));
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_TRUE(hasErrorLine(both.err, "not both")) << both.err;
}

// The editor's histogram of an int16 volume (counted per value) against the same voxels as
// float32 (the generic path, binning each voxel): the same range and the same counts, and
// every voxel counted once; the extreme values land in the first and last bins.
TEST(Histogram, Int16CountsPerValueAsTheFloatPathBinsEachVoxel) {
  io::Volume ints, floats;
  ints.type = core::VoxelType::Int16;
  floats.type = core::VoxelType::Float32;
  ints.rescale = floats.rescale = io::Rescale{1, -1024};
  uint32_t state = 7;
  for (int n = 0; n < 200000; ++n) {
    state = state * 1664525u + 1013904223u;
    const int16_t v = n == 0 ? int16_t(-3000) : n == 1 ? int16_t(31000) : int16_t(int(state >> 20) - 2048);
    ints.int16Voxels.push_back(v);
    floats.floatVoxels.push_back(float(v));
  }
  for (int bins : {256, 97}) {
    const ui::Histogram a = ui::computeHistogram(ints, bins), b = ui::computeHistogram(floats, bins);
    EXPECT_EQ(a.minValue, -3000 - 1024);
    EXPECT_EQ(a.maxValue, 31000 - 1024);
    EXPECT_EQ(a.minValue, b.minValue);
    EXPECT_EQ(a.maxValue, b.maxValue);
    ASSERT_EQ(a.counts.size(), size_t(bins));
    EXPECT_EQ(a.counts, b.counts);
    double total = 0;
    for (double c : a.counts) total += c;
    EXPECT_EQ(total, 200000);
    EXPECT_GE(a.counts.front(), 1);
    EXPECT_GE(a.counts.back(), 1);
  }
}

}  // namespace
}  // namespace wstest
