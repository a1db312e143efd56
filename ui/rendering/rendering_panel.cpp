#include "ui/rendering/rendering_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QToolButton>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/busy_cursor.h"
#include "ui/loading/open_series.h"
#include "ui/rendering/tf_editor.h"
#include "ui/rendering/tf_file.h"

namespace ui {

namespace {
const char* kTfFilter = "Transfer functions (*.json)";
constexpr int kQualityCount = static_cast<int>(render::kQualities.size());

struct RendererState {
  render::RendererChoice choice = render::RendererChoice::Auto;
  std::optional<std::string> glRenderer;  // probed once
  std::optional<render::RendererDecision> decision;
};
RendererState& rendererState() {
  static RendererState state;
  return state;
}

// GL_RENDERER of a throw-away Qt context on the default format: what the 3D view gets.
std::string probeGlRenderer() {
  QOffscreenSurface surface;
  surface.create();
  QOpenGLContext context;
  if (!context.create() || !context.makeCurrent(&surface)) return {};
  const auto* name = reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
  std::string out = name ? name : "";
  context.doneCurrent();
  return out;
}

// The stored voxels' range from the series' histogram (exact: it is binned over the voxels'
// min and max), so the picker need not scan the volume for the CPU ray caster's tables.
std::array<double, 2> voxelRangeOf(const OpenSeries& s) {
  const core::Rescale& r = s.scene.volume.rescale;
  double a = (s.histogram.minValue - r.intercept) / r.slope, b = (s.histogram.maxValue - r.intercept) / r.slope;
  if (a > b) std::swap(a, b);
  if (s.scene.volume.type == core::VoxelType::Int16) a = std::round(a), b = std::round(b);
  return {a, b};
}
}  // namespace

void setRendererChoice(render::RendererChoice choice) {
  RendererState& st = rendererState();
  if (st.decision && st.choice == choice) return;
  st.choice = choice;
  st.decision.reset();
}

const render::RendererDecision& rendererDecision() {
  RendererState& st = rendererState();
  if (!st.decision) {
    if (!st.glRenderer) st.glRenderer = probeGlRenderer();  // named in the reason whatever the choice
    st.decision = render::decideRenderer(st.choice, st.glRenderer.value_or(""));
    std::fprintf(stderr, "sightline: 3D renderer: %s: %s\n", render::rendererName(st.decision->renderer).c_str(),
                 st.decision->reason.c_str());
  }
  return *st.decision;
}

RenderingPanel::RenderingPanel(QWidget* parent) : QWidget(parent) {
  buildActions();
  auto* form = new QFormLayout(this);
  presetBox_ = new QComboBox;
  presetBox_->setObjectName("presetBox");
  const std::vector<std::string> presets = picking::presetNames();
  for (const std::string& name : presets) presetBox_->addItem(QString::fromStdString(name));
  connect(presetBox_, qOverload<int>(&QComboBox::activated), this, [this, presets](int i) {
    // Interactive: scrubbing through the presets draws each at the level of detail.
    if (i >= 0 && i < static_cast<int>(presets.size())) applyTransferFunction(picking::preset(presets[static_cast<size_t>(i)]), true);
  });
  form->addRow("Preset", presetBox_);
  auto* tfFileRow = new QHBoxLayout;
  for (QAction* a : {openAction_, saveAction_}) {
    auto* button = new QToolButton;
    button->setDefaultAction(a);
    tfFileRow->addWidget(button);
  }
  tfFileRow->addStretch();
  form->addRow("File", tfFileRow);
  tfEditor_ = new TfEditor;
  connect(tfEditor_, &TfEditor::opacityEdited, this, [this](const picking::PiecewiseLinear& opacity) {
    if (!series_) return;
    series_->scene.tf.scalarOpacity = opacity;
    preset_.reset();
    showPreset();
    emit sceneChanged(tfEditor_->dragging());
    emit edited("Edit Opacity");
  });
  connect(tfEditor_, &TfEditor::colourEdited, this, [this](const std::vector<std::array<double, 4>>& colour) {
    if (!series_) return;
    series_->scene.tf.color = colour;
    preset_.reset();
    showPreset();
    emit sceneChanged(tfEditor_->dragging());
    emit edited("Edit Colour");
  });
  connect(tfEditor_, &TfEditor::dragStarted, this, &RenderingPanel::editStarted);
  connect(tfEditor_, &TfEditor::dragFinished, this, &RenderingPanel::editFinished);
  form->addRow(tfEditor_);
  shadeBox_ = new QCheckBox("Shading");
  connect(shadeBox_, &QCheckBox::toggled, this, [this](bool on) {
    if (!series_) return;
    series_->scene.tf.shade = on;
    changeSceneAndWait();
    emit edited(on ? "Shading On" : "Shading Off");
  });
  form->addRow(shadeBox_);
  gradientBox_ = new QCheckBox("Gradient opacity");
  gradientBox_->setObjectName("gradientOpacityBox");
  gradientBox_->setToolTip("Make uniform regions transparent and keep their boundaries (changes what is seen and picked)");
  connect(gradientBox_, &QCheckBox::toggled, this, [this](bool on) {
    if (!series_) return;
    // A TF without its own gradient function gets a ramp: transparent where the value is
    // flat, opaque from 100 units per mm (HU/mm for CT).
    if (on && series_->scene.tf.gradientOpacity.points.empty()) series_->scene.tf.gradientOpacity.points = {{0, 0}, {100, 1}};
    series_->scene.gradientOpacity = on;
    changeSceneAndWait();
    emit edited(on ? "Gradient Opacity On" : "Gradient Opacity Off");
  });
  form->addRow(gradientBox_);
  qualityBox_ = new QComboBox;
  qualityBox_->setObjectName("qualityBox");
  qualityBox_->addItems({"Fast (2 x voxel)", "Normal (1 x voxel)", "High (0.5 x voxel)"});
  qualityBox_->setCurrentIndex(1);
  qualityBox_->setToolTip("Sample distance along each ray, relative to the smallest voxel spacing");
  connect(qualityBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    if (!series_ || i < 0 || i >= kQualityCount) return;
    quality_ = render::kQualities[static_cast<size_t>(i)];
    series_->scene.sampleDistanceMm = render::sampleDistanceMm(*quality_, series_->minSpacingMm);
    showQuality();  // drops the TF's own entry
    changeSceneAndWait();
    emit edited("Quality");
  });
  form->addRow("Quality", qualityBox_);
  blendBox_ = new QComboBox;
  blendBox_->addItems({"Composite", "Maximum intensity (MIP)"});
  connect(blendBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    if (!series_) return;
    series_->scene.blend = i == 1 ? picking::BlendMode::MaximumIntensity : picking::BlendMode::Composite;
    changeSceneAndWait();
    emit edited("Blend Mode");
  });
  form->addRow("Blend", blendBox_);
  rendererBox_ = new QComboBox;
  rendererBox_->setObjectName("rendererBox");
  rendererBox_->addItems({"Auto", "GPU ray caster", "CPU ray caster"});
  rendererBox_->setToolTip(
      "Auto: VTK's CPU ray caster where OpenGL is software (llvmpipe, softpipe, SwiftShader), the GPU ray "
      "caster on hardware OpenGL. The picker simulates whichever draws.");
  rendererBox_->setCurrentIndex(static_cast<int>(rendererState().choice));
  connect(rendererBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    if (i < 0 || i > 2) return;
    setRendererChoice(static_cast<render::RendererChoice>(i));
    const render::RendererDecision& d = rendererDecision();
    emit message(QString("3D view: %1 (%2)")
                     .arg(QString::fromStdString(render::rendererName(d.renderer)), QString::fromStdString(d.reason)),
                 8000);
    if (!series_ || series_->scene.renderer == d.renderer) return;
    series_->scene.renderer = d.renderer;
    // Back on the GPU ray caster, the TF's gradient opacity is drawn again.
    series_->scene.gradientOpacity = !series_->scene.tf.gradientOpacity.points.empty();
    refuseWhatTheRendererCannotDraw();
    changeSceneAndWait();
  });
  form->addRow("Renderer", rendererBox_);
  setSeries(nullptr);
}

void RenderingPanel::buildActions() {
  openAction_ = new QAction("Open &Transfer Function...", this);
  openAction_->setIconText("Open...");  // the dock's button
  openAction_->setToolTip("Load a transfer function file (JSON): the 3D view, the picker and the editor use it");
  connect(openAction_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open Transfer Function", QString(), kTfFilter);
    if (!path.isEmpty()) openTransferFunction(path);
  });
  saveAction_ = new QAction("Save Transfer F&unction...", this);
  saveAction_->setIconText("Save...");
  saveAction_->setToolTip("Save the transfer function in use, with your edits, as a file sightline-cli pick --tf reads");
  connect(saveAction_, &QAction::triggered, this, [this] {
    // The TF's name as a file name (a file without "name" is named by its path).
    QString base = QFileInfo(QString::fromStdString(transferFunctionInUse().name)).fileName();
    if (base.endsWith(".json")) base.chop(5);
    const QString suggested = base.replace(QRegularExpression("[^A-Za-z0-9._-]"), "_") + ".json";
    QString path = QFileDialog::getSaveFileName(this, "Save Transfer Function", suggested, kTfFilter);
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += ".json";
    QString error;
    if (!saveTransferFunction(path, &error)) QMessageBox::warning(this, "Save Transfer Function", error);
  });
}

void RenderingPanel::setSeries(std::shared_ptr<OpenSeries> series) {
  series_ = std::move(series);
  for (QAction* a : {openAction_, saveAction_}) a->setEnabled(series_ != nullptr);
  if (!series_) return;
  series_->scene.renderer = rendererDecision().renderer;
  series_->scene.voxelRange = voxelRangeOf(*series_);
  refuseWhatTheRendererCannotDraw();
  {
    const QSignalBlocker b(rendererBox_);
    rendererBox_->setCurrentIndex(static_cast<int>(rendererState().choice));
  }
  tfEditor_->setHistogram(series_->histogram);
  showChoice();
}

void RenderingPanel::showChoice() {
  const picking::TransferFunction& tf = series_->scene.tf;
  const auto& names = picking::presetNames();
  const bool isPreset = std::find(names.begin(), names.end(), tf.name) != names.end() &&
                        sameTransferFunction(tf, picking::preset(tf.name));
  preset_ = isPreset ? std::optional(tf.name) : std::nullopt;
  quality_ = render::qualityOf(series_->scene.sampleDistanceMm, series_->minSpacingMm);
  showPreset();
  showQuality();
  tfEditor_->setTransferFunction(tf);
  const QSignalBlocker b1(shadeBox_), b2(blendBox_), b3(gradientBox_);
  shadeBox_->setChecked(tf.shade);
  gradientBox_->setChecked(series_->scene.gradientOpacity);
  blendBox_->setCurrentIndex(series_->scene.blend == picking::BlendMode::MaximumIntensity ? 1 : 0);
}

RenderingChoice RenderingPanel::choice() const {
  if (!series_) return {};
  const picking::Scene& s = series_->scene;
  return {s.tf, s.gradientOpacity, s.sampleDistanceMm, s.blend};
}

void RenderingPanel::apply(const RenderingChoice& choice) {
  if (!series_) return;
  picking::Scene& s = series_->scene;
  s.tf = choice.tf;
  s.gradientOpacity = choice.gradientOpacity;
  s.sampleDistanceMm = choice.sampleDistanceMm;
  s.blend = choice.blend;
  refuseWhatTheRendererCannotDraw();
  showChoice();
  changeSceneAndWait();
}

void RenderingPanel::changeSceneAndWait(bool interactive) {
  const BusyCursor busy;
  emit sceneChanged(interactive);
}

void RenderingPanel::refuseWhatTheRendererCannotDraw() {
  const std::vector<std::string> refused = picking::refusedEffects(series_->scene);
  if (refused.empty()) return;
  // Only gradient opacity is ever refused (picking::refusedEffects): off for the renderer and
  // the picker alike, and said so. (Scissors cuts, which the CPU ray caster cannot draw
  // either, are left out of the scene by ui/cuts.)
  series_->scene.gradientOpacity = false;
  emit message(QString::fromStdString("Not drawn: " + refused.front()), 10000);
}

void RenderingPanel::setPreset(const std::string& name) { setTransferFunction(picking::preset(name)); }

void RenderingPanel::setTransferFunction(const picking::TransferFunction& tf) { applyTransferFunction(tf, false); }

void RenderingPanel::applyTransferFunction(const picking::TransferFunction& tf, bool interactive) {
  if (!series_) return;
  series_->scene.tf = tf;
  series_->scene.gradientOpacity = !tf.gradientOpacity.points.empty();
  refuseWhatTheRendererCannotDraw();
  if (tf.sampleDistanceMm > 0) {
    series_->scene.sampleDistanceMm = tf.sampleDistanceMm;
    quality_ = render::qualityOf(tf.sampleDistanceMm, series_->minSpacingMm);
  }
  // A preset, or a file that holds one exactly (its name and every value).
  const auto& names = picking::presetNames();
  const bool isPreset = std::find(names.begin(), names.end(), tf.name) != names.end() &&
                        sameTransferFunction(tf, picking::preset(tf.name));
  preset_ = isPreset ? std::optional(tf.name) : std::nullopt;
  showPreset();
  showQuality();
  tfEditor_->setTransferFunction(series_->scene.tf);
  {
    const QSignalBlocker b(shadeBox_), b2(gradientBox_);
    shadeBox_->setChecked(series_->scene.tf.shade);
    gradientBox_->setChecked(series_->scene.gradientOpacity);
  }
  changeSceneAndWait(interactive);
  emit edited(preset_ ? QString("Preset %1").arg(QString::fromStdString(*preset_)) : QString("Transfer Function"));
}

picking::TransferFunction RenderingPanel::transferFunctionInUse() const {
  if (!series_) return {};
  picking::TransferFunction tf = series_->scene.tf;
  tf.sampleDistanceMm = quality_ == render::Quality::Normal ? 0.0 : series_->scene.sampleDistanceMm;
  if (!series_->scene.gradientOpacity) tf.gradientOpacity.points.clear();
  return tf;
}

bool RenderingPanel::openTransferFunction(const QString& path) {
  if (!series_) {
    emit message("Open a study first, then its transfer function", 5000);
    return false;
  }
  picking::TransferFunction tf;
  try {
    tf = readTransferFunctionFile(path.toStdString());
  } catch (const std::exception& e) {
    showError(QString::fromStdString(e.what()));
    return false;
  }
  setTransferFunction(tf);
  emit message(QString("Transfer function %1 from %2").arg(QString::fromStdString(tf.name), path), 5000);
  return true;
}

bool RenderingPanel::saveTransferFunction(const QString& path, QString* error) {
  if (!series_) {
    if (error) *error = "no study is open: there is no transfer function to save";
    return false;
  }
  try {
    writeTransferFunctionFile(path.toStdString(), transferFunctionInUse());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  emit message(QString("Transfer function saved to %1").arg(path), 5000);
  return true;
}

void RenderingPanel::showError(const QString& text) {
  emit message("Could not open: " + text, 10000);
  auto* box = new QMessageBox(QMessageBox::Critical, "Could Not Open Transfer Function", text, QMessageBox::Ok, this);
  box->setObjectName("tfErrorDialog");
  box->setInformativeText("The transfer function in use is unchanged.");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void RenderingPanel::showPreset() {
  const int presets = static_cast<int>(picking::presetNames().size());
  const QSignalBlocker b(presetBox_);
  while (presetBox_->count() > presets) presetBox_->removeItem(presets);
  if (preset_) {
    presetBox_->setCurrentIndex(presetBox_->findText(QString::fromStdString(*preset_)));
    return;
  }
  presetBox_->addItem(QString("Custom: %1").arg(QString::fromStdString(series_->scene.tf.name)));
  presetBox_->setCurrentIndex(presets);
}

void RenderingPanel::showQuality() {
  const QSignalBlocker b(qualityBox_);
  while (qualityBox_->count() > kQualityCount) qualityBox_->removeItem(kQualityCount);
  if (quality_) {
    qualityBox_->setCurrentIndex(static_cast<int>(*quality_));
    return;
  }
  qualityBox_->addItem(QString("Transfer function's (%1 mm)").arg(series_->scene.sampleDistanceMm, 0, 'g', 4));
  qualityBox_->setCurrentIndex(kQualityCount);
}

}  // namespace ui
