#include "ui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QTextBrowser>
#include <QToolBar>
#include <QToolButton>
#include <QVTKOpenGLNativeWidget.h>
#include <QVBoxLayout>
#include <vtkRenderWindow.h>
#include <algorithm>
#include <cmath>

#include "ui/demo_study.h"
#include "ui/dvr_view.h"
#include "ui/help_text.h"
#include "ui/load_worker.h"
#include "ui/mpr_view.h"
#include "ui/pick_camera.h"
#include "ui/profile_plot.h"
#include "ui/tf_editor.h"
#include "ui/tf_file.h"
#include "ui/window_level.h"

namespace ui {

namespace {
constexpr int kMaxRecentFolders = 8;
// Contrast vessels, kidneys and bone over a faint body: the demo's anatomy at a glance.
const char* kDemoPreset = "ct-angio";
const char* kRecentKey = "recentFolders";
// A second click within this many logical pixels of the last one, with the camera unchanged,
// is "the same spot": it hides (or shows) the DVR instead of picking again.
constexpr double kSameSpotPx = 3.0;
// Fast, Normal, High in the quality box; a TF's own sample distance is an extra entry after them.
constexpr int kQualityCount = 3;
const char* kTfFilter = "Transfer functions (*.json)";

constexpr picking::Method kMethods[] = {
    picking::Method::Wysiwyp,  picking::Method::FirstHit, picking::Method::Threshold,
    picking::Method::Isovalue, picking::Method::MaxValue, picking::Method::MaxContribution};

const char* methodLabel(picking::Method m) {
  switch (m) {
    case picking::Method::Wysiwyp: return "WYSIWYP (largest opacity jump)";
    case picking::Method::FirstHit: return "First hit";
    case picking::Method::Threshold: return "Accumulated opacity threshold";
    case picking::Method::Isovalue: return "Per-sample isovalue (VTK)";
    case picking::Method::MaxValue: return "Maximum value";
    case picking::Method::MaxContribution: return "Maximum contribution";
  }
  return "";
}

bool sameCamera(const picking::Camera& a, const picking::Camera& b) {
  const double eps = 1e-6;
  return core::norm(a.positionLps - b.positionLps) < eps && core::norm(a.focalPointLps - b.focalPointLps) < eps &&
         core::norm(a.viewUp - b.viewUp) < eps && std::abs(a.viewAngleDeg - b.viewAngleDeg) < eps &&
         a.parallel == b.parallel && std::abs(a.parallelScaleMm - b.parallelScaleMm) < eps;
}

QString lpsText(const core::Vec3& p) {
  return QString("(%1, %2, %3)").arg(p.x, 0, 'f', 1).arg(p.y, 0, 'f', 1).arg(p.z, 0, 'f', 1);
}

// A pane's frame: a thin border, so the 2x2 grid reads as four views.
QWidget* framed(QWidget* content) {
  auto* frame = new QWidget;
  frame->setAutoFillBackground(true);
  QPalette p = frame->palette();
  p.setColor(QPalette::Window, QColor(60, 60, 66));
  frame->setPalette(p);
  auto* layout = new QVBoxLayout(frame);
  layout->setContentsMargins(1, 1, 1, 1);
  layout->addWidget(content);
  return frame;
}
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Sightline");
  setAcceptDrops(true);
  loader_ = new LoadWorker(this);
  buildPanes();
  buildActions();
  buildMenus();
  buildToolBar();
  buildDocks();
  buildStatusBar();
  connectLoader();
  connectPanes();
  resize(1600, 1000);
}

MainWindow::~MainWindow() = default;

// ---- layout ---------------------------------------------------------------------------

void MainWindow::buildPanes() {
  dvr_ = new DvrView;
  mpr_[0] = new MprView(PatientPlane::Axial);
  mpr_[1] = new MprView(PatientPlane::Coronal);
  mpr_[2] = new MprView(PatientPlane::Sagittal);
  auto* grid = new QWidget;
  auto* layout = new QGridLayout(grid);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  // 3D top-left, axial top-right, coronal bottom-left, sagittal bottom-right.
  panes_ = {framed(dvr_), framed(mpr_[0]), framed(mpr_[1]), framed(mpr_[2])};
  for (int i = 0; i < 4; ++i) layout->addWidget(panes_[i], i / 2, i % 2);
  setCentralWidget(grid);
}

void MainWindow::toggleMaximise(QWidget* pane) {
  auto it = std::find(panes_.begin(), panes_.end(), pane);
  if (it == panes_.end()) {  // a pane's content: find its frame
    it = std::find_if(panes_.begin(), panes_.end(), [pane](QWidget* f) { return f->isAncestorOf(pane); });
    if (it == panes_.end()) return;
  }
  QWidget* frame = *it;
  maximised_ = maximised_ == frame ? nullptr : frame;
  for (QWidget* f : panes_) f->setVisible(!maximised_ || f == maximised_);
  renderAll();
}

void MainWindow::buildActions() {
  openAction_ = new QAction("&Open DICOM Folder...", this);
  openAction_->setShortcut(QKeySequence::Open);
  connect(openAction_, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, "Open DICOM Folder");
    if (!dir.isEmpty()) openFolder(dir);
  });
  frontAction_ = new QAction("Pick &Front Surface", this);
  frontAction_->setCheckable(true);
  frontAction_->setShortcut(Qt::Key_F);
  frontAction_->setToolTip("Place picks on the front of the visible structure instead of its centre (F)");
  hideDvrAction_ = new QAction("&Hide 3D Volume", this);
  hideDvrAction_->setCheckable(true);
  hideDvrAction_->setShortcut(Qt::Key_H);
  hideDvrAction_->setToolTip("Hide the volume rendering to see the slice unobstructed (H)");
  connect(hideDvrAction_, &QAction::toggled, this, [this](bool hidden) { setDvrShown(!hidden); });

  openTfAction_ = new QAction("Open &Transfer Function...", this);
  openTfAction_->setIconText("Open...");  // the Rendering dock's button
  openTfAction_->setToolTip("Load a transfer function file (JSON): the 3D view, the picker and the editor use it");
  connect(openTfAction_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open Transfer Function", QString(), kTfFilter);
    if (!path.isEmpty()) openTransferFunction(path);
  });
  saveTfAction_ = new QAction("Save Transfer F&unction...", this);
  saveTfAction_->setIconText("Save...");
  saveTfAction_->setToolTip("Save the transfer function in use, with your edits, as a file sightline-cli pick --tf reads");
  connect(saveTfAction_, &QAction::triggered, this, [this] {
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
  for (QAction* a : {openTfAction_, saveTfAction_}) a->setEnabled(false);  // until a study is open
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction(openAction_);
  recentMenu_ = file->addMenu("Open &Recent");
  refreshRecentMenu();
  file->addAction("Open &Demo Study", this, &MainWindow::openDemo);
  file->addSeparator();
  file->addAction(openTfAction_);
  file->addAction(saveTfAction_);
  file->addSeparator();
  file->addAction("Save &Screenshot...", this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save Screenshot", "sightline.png", "PNG images (*.png)");
    QString error;
    if (!path.isEmpty() && !saveScreenshot(path, &error)) QMessageBox::warning(this, "Save Screenshot", error);
  }, QKeySequence("Ctrl+Shift+S"));
  file->addAction("&Export Picks (Slicer .mrk.json)...", this, [this] {
    if (picks_.empty()) {
      statusBar()->showMessage("No picks to export yet: click the 3D view first", 5000);
      return;
    }
    const QString path = QFileDialog::getSaveFileName(this, "Export Picks", "picks.mrk.json", "Slicer markups (*.mrk.json)");
    QString error;
    if (!path.isEmpty() && !exportPicks(path, &error)) QMessageBox::warning(this, "Export Picks", error);
  }, QKeySequence("Ctrl+E"));
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = viewMenu_ = menuBar()->addMenu("&View");
  view->addAction(hideDvrAction_);
  view->addAction("&Reset Views", this, [this] {
    dvr_->resetCamera();
    for (MprView* m : mpr_) m->resetView();
  }, QKeySequence("Ctrl+R"));
  view->addAction("Restore 2x2 &Layout", this, [this] {
    if (maximised_) toggleMaximise(maximised_);
  });
  QMenu* wl = view->addMenu("&Window/Level");
  for (const WindowLevelPreset& p : ctWindowLevelPresets()) {
    const WindowLevel v = p.windowLevel;
    wl->addAction(QString("%1 (W %2, L %3)").arg(QString::fromStdString(p.name)).arg(v.window).arg(v.level), this,
                  [this, v] { applyWindowLevel(v.window, v.level, nullptr); });
  }

  QMenu* pickMenu = menuBar()->addMenu("&Pick");
  auto* group = methodActions_ = new QActionGroup(this);
  for (picking::Method m : kMethods) {
    QAction* a = pickMenu->addAction(methodLabel(m), this, [this, m] { setMethod(m); });
    a->setCheckable(true);
    a->setChecked(m == picking::Method::Wysiwyp);
    a->setData(static_cast<int>(m));
    group->addAction(a);
  }
  pickMenu->addSeparator();
  pickMenu->addAction(frontAction_);
  pickMenu->addAction("&Clear Picks", this, [this] {
    picks_.clear();
    statusBar()->showMessage("Picks cleared", 3000);
  });

  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&Mouse, Keys and Conventions", this, &MainWindow::showHelp, QKeySequence::HelpContents);
  help->addAction("&About Sightline", this, &MainWindow::showAbout);
}

void MainWindow::buildToolBar() {
  QToolBar* bar = addToolBar("Main");
  bar->setObjectName("mainToolBar");
  bar->setMovable(false);
  bar->addAction(openAction_);
  bar->addSeparator();
  bar->addWidget(new QLabel(" Pick: "));
  methodBox_ = new QComboBox;
  for (picking::Method m : kMethods) methodBox_->addItem(methodLabel(m), static_cast<int>(m));
  methodBox_->setToolTip("Which picking method a click in the 3D view uses");
  connect(methodBox_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { setMethod(kMethods[i]); });
  bar->addWidget(methodBox_);
  bar->addAction(frontAction_);
  bar->addAction(hideDvrAction_);
}

void MainWindow::buildDocks() {
  auto* rendering = new QWidget;
  auto* form = new QFormLayout(rendering);
  presetBox_ = new QComboBox;
  presetBox_->setObjectName("presetBox");
  const std::vector<std::string> presets = picking::presetNames();
  for (const std::string& name : presets) presetBox_->addItem(QString::fromStdString(name));
  connect(presetBox_, qOverload<int>(&QComboBox::activated), this, [this, presets](int i) {
    if (i >= 0 && i < static_cast<int>(presets.size())) setPreset(presets[static_cast<size_t>(i)]);
  });
  form->addRow("Preset", presetBox_);
  auto* tfFileRow = new QHBoxLayout;
  for (QAction* a : {openTfAction_, saveTfAction_}) {
    auto* button = new QToolButton;
    button->setDefaultAction(a);
    tfFileRow->addWidget(button);
  }
  tfFileRow->addStretch();
  form->addRow("File", tfFileRow);
  tfEditor_ = new TfEditor;
  connect(tfEditor_, &TfEditor::opacityEdited, this, [this](const picking::PiecewiseLinear& opacity) {
    if (!study_) return;
    study_->scene.tf.scalarOpacity = opacity;
    showTransferFunctionName();
    sceneChanged();
  });
  form->addRow(tfEditor_);
  shadeBox_ = new QCheckBox("Shading");
  connect(shadeBox_, &QCheckBox::toggled, this, [this](bool on) {
    if (!study_) return;
    study_->scene.tf.shade = on;
    sceneChanged();
  });
  form->addRow(shadeBox_);
  qualityBox_ = new QComboBox;
  qualityBox_->setObjectName("qualityBox");
  qualityBox_->addItems({"Fast (2 x voxel)", "Normal (1 x voxel)", "High (0.5 x voxel)"});
  qualityBox_->setCurrentIndex(1);
  qualityBox_->setToolTip("Sample distance along each ray, relative to the smallest voxel spacing");
  connect(qualityBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    if (!study_ || i < 0 || i >= kQualityCount) return;
    study_->scene.sampleDistanceMm = study_->minSpacingMm * sampleDistanceFactor(static_cast<Quality>(i));
    showQuality();  // drops the TF's own entry
    sceneChanged();
  });
  form->addRow("Quality", qualityBox_);
  blendBox_ = new QComboBox;
  blendBox_->addItems({"Composite", "Maximum intensity (MIP)"});
  connect(blendBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    if (!study_) return;
    study_->scene.blend = i == 1 ? picking::BlendMode::MaximumIntensity : picking::BlendMode::Composite;
    sceneChanged();
  });
  form->addRow("Blend", blendBox_);
  auto* renderingDock = new QDockWidget("Rendering", this);
  renderingDock->setObjectName("renderingDock");
  renderingDock->setWidget(rendering);
  addDockWidget(Qt::RightDockWidgetArea, renderingDock);

  profile_ = new ProfilePlot;
  auto* profileDock = new QDockWidget("Ray Profile", this);
  profileDock->setObjectName("profileDock");
  profileDock->setWidget(profile_);
  addDockWidget(Qt::RightDockWidgetArea, profileDock);
  resizeDocks({renderingDock, profileDock}, {320, 520}, Qt::Vertical);
  resizeDocks({renderingDock}, {400}, Qt::Horizontal);

  viewMenu_->addSeparator();
  viewMenu_->addAction(renderingDock->toggleViewAction());
  viewMenu_->addAction(profileDock->toggleViewAction());
}

void MainWindow::buildStatusBar() {
  cursorLabel_ = new QLabel;
  cursorLabel_->setMinimumWidth(420);
  pickLabel_ = new QLabel("Click the 3D view to place a slice through what you see");
  progress_ = new QProgressBar;
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(220);
  cancelButton_ = new QPushButton("Cancel");
  connect(cancelButton_, &QPushButton::clicked, loader_, &LoadWorker::cancel);
  statusBar()->addWidget(cursorLabel_);
  statusBar()->addWidget(pickLabel_, 1);
  // What the loader had to assume (tilt, gaps, 4D...) stays in view while the study is open;
  // a status message alone would be gone after a few seconds.
  warningsLabel_ = new QLabel(this);
  warningsLabel_->setObjectName("loadWarnings");
  warningsLabel_->setStyleSheet("color: #e0a030;");
  warningsLabel_->hide();
  statusBar()->addPermanentWidget(warningsLabel_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancelButton_);
  setLoadingUi(false);
}

// ---- loading --------------------------------------------------------------------------

void MainWindow::connectLoader() {
  connect(loader_, &LoadWorker::progress, this, [this](double fraction, const QString& stage) {
    progress_->setValue(static_cast<int>(fraction * 100));
    progress_->setFormat(stage + " %p%");
  });
  connect(loader_, &LoadWorker::scanned, this, &MainWindow::chooseAndLoad);
  connect(loader_, &LoadWorker::loaded, this,
          [this](const std::shared_ptr<const io::Volume>& volume, const QString& label) {
            setLoadingUi(false);
            try {
              openStudy(volume, label);
              addRecentFolder(label);
            } catch (const std::exception& e) {
              showLoadError(QString("cannot display %1: %2").arg(label, e.what()), label);
            }
          });
  connect(loader_, &LoadWorker::failed, this, [this](const QString& message, const QString& details) {
    setLoadingUi(false);
    showLoadError(message, details);
  });
  connect(loader_, &LoadWorker::cancelled, this, [this] {
    setLoadingUi(false);
    statusBar()->showMessage("Loading cancelled; the open study is unchanged", 5000);
    emit loadCancelled();
  });
}

bool MainWindow::loading() const { return loader_->busy(); }

void MainWindow::openFolder(const QString& path) {
  if (loader_->busy()) {
    statusBar()->showMessage("Still loading; cancel first to open another folder", 5000);
    return;
  }
  if (!QFileInfo::exists(path)) {
    showLoadError(QString("%1 does not exist").arg(path), QString("Folder:\n%1").arg(path));
    return;
  }
  setLoadingUi(true);
  loader_->scan(QFileInfo(path).absoluteFilePath());
}

void MainWindow::chooseAndLoad(const QString& path, const std::vector<io::SeriesInfo>& series) {
  if (series.empty()) {
    setLoadingUi(false);
    showLoadError(QString("no image series in %1").arg(path), path);
    return;
  }
  size_t chosen = 0;
  for (size_t i = 1; i < series.size(); ++i)
    if (series[i].images > series[chosen].images) chosen = i;
  if (series.size() > 1 && !chooseSeriesAutomatically_) {
    QStringList items;
    for (const io::SeriesInfo& s : series) {
      const auto& d = s.grid.dims;
      items << QString("%1 %2 - %3 images, %4 x %5 x %6")
                   .arg(QString::fromStdString(s.modality), QString::fromStdString(s.description))
                   .arg(s.images)
                   .arg(d[0])
                   .arg(d[1])
                   .arg(d[2]);
    }
    bool ok = false;
    const QString item = QInputDialog::getItem(this, "Choose a Series", QString("%1 holds several series:").arg(path),
                                               items, static_cast<int>(chosen), false, &ok);
    if (!ok) {
      setLoadingUi(false);
      statusBar()->showMessage("No series chosen; the open study is unchanged", 5000);
      return;
    }
    chosen = static_cast<size_t>(items.indexOf(item));
  }
  loader_->load(series[chosen], path);
}

void MainWindow::showLoadError(const QString& message, const QString& details) {
  statusBar()->showMessage("Could not open: " + message, 10000);
  auto* box = new QMessageBox(QMessageBox::Critical, "Could Not Open", message, QMessageBox::Ok, this);
  box->setObjectName("loadErrorDialog");
  box->setInformativeText(study_ ? "The study already open stays open." : "Use File > Open DICOM Folder to try another.");
  box->setDetailedText(details.isEmpty() ? message : details);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // not exec(): loading must not block, and tests can find and close it
  emit loadFailed(message, details);
}

void MainWindow::showTransferFunctionError(const QString& message) {
  statusBar()->showMessage("Could not open: " + message, 10000);
  auto* box = new QMessageBox(QMessageBox::Critical, "Could Not Open Transfer Function", message, QMessageBox::Ok, this);
  box->setObjectName("tfErrorDialog");
  box->setInformativeText("The transfer function in use is unchanged.");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::setLoadingUi(bool loading) {
  progress_->setVisible(loading);
  cancelButton_->setVisible(loading);
  progress_->setValue(0);
  openAction_->setEnabled(!loading);
}

void MainWindow::addRecentFolder(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(kRecentKey).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentFolders) recent.removeLast();
  settings.setValue(kRecentKey, recent);
  refreshRecentMenu();
}

void MainWindow::refreshRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value(kRecentKey).toStringList();
  for (const QString& path : recent) recentMenu_->addAction(path, this, [this, path] { openFolder(path); });
  recentMenu_->setEnabled(!recent.isEmpty());
}

// The preset is part of opening, so whoever reacts to studyOpened sees it (and may replace it).
void MainWindow::openDemo() { openStudy(demoVolume(), "Demo study", kDemoPreset); }

void MainWindow::openStudy(std::shared_ptr<const io::Volume> volume, const QString& label,
                           const std::string& presetName) {
  std::shared_ptr<Study> study = makeStudy(volume, label);  // throws before anything changes
  if (!presetName.empty()) applyPreset(study->scene, presetName);
  study_ = std::move(study);
  lastPick_.reset();
  profile_->clear();
  showTransferFunctionName();
  showQuality();
  for (QAction* a : {openTfAction_, saveTfAction_}) a->setEnabled(true);
  tfEditor_->setHistogram(study_->histogram);
  tfEditor_->setTransferFunction(study_->scene.tf);
  {
    const QSignalBlocker b1(shadeBox_), b3(blendBox_);
    shadeBox_->setChecked(study_->scene.tf.shade);
    blendBox_->setCurrentIndex(0);
  }
  {
    const QSignalBlocker b(hideDvrAction_);
    hideDvrAction_->setChecked(false);
  }
  for (MprView* m : mpr_) m->setVolume(study_->data.image, study_->data.modelToLps, volume);
  dvr_->setStudy(study_);
  const WindowLevel wl = mpr_[0]->windowLevel();
  dvr_->setSliceWindowLevel(wl.window, wl.level);
  const core::Grid& g = volume->grid;
  setWindowTitle(QString("Sightline - %1").arg(label));
  pickLabel_->setText(QString("%1: %2 x %3 x %4 voxels of %5 x %6 x %7 mm. Click the 3D view to place a slice.")
                          .arg(QString::fromStdString(volume->description.empty() ? volume->modality : volume->description))
                          .arg(g.dims[0]).arg(g.dims[1]).arg(g.dims[2])
                          .arg(g.spacingMm[0], 0, 'g', 3).arg(g.spacingMm[1], 0, 'g', 3).arg(g.spacingMm[2], 0, 'g', 3));
  QStringList warnings;
  for (const std::string& w : volume->warnings) warnings << QString::fromStdString(w);
  warningsLabel_->setText(warnings.size() == 1 ? "1 load warning" : QString("%1 load warnings").arg(warnings.size()));
  warningsLabel_->setToolTip("The loader warned:\n" + warnings.join("\n"));
  warningsLabel_->setVisible(!warnings.isEmpty());
  if (!warnings.isEmpty()) statusBar()->showMessage("warning: " + warnings.front(), 10000);
  renderAll();
  emit studyOpened();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls() && event->mimeData()->urls().first().isLocalFile()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = event->mimeData()->urls().first().toLocalFile();
  event->acceptProposedAction();
  openFolder(path);
}

// ---- scene and picking ----------------------------------------------------------------

void MainWindow::setPreset(const std::string& name) { setTransferFunction(picking::preset(name)); }

void MainWindow::setTransferFunction(const picking::TransferFunction& tf) {
  if (!study_) return;
  study_->scene.tf = tf;
  study_->scene.gradientOpacity = !tf.gradientOpacity.points.empty();
  if (tf.sampleDistanceMm > 0) study_->scene.sampleDistanceMm = tf.sampleDistanceMm;
  showTransferFunctionName();
  showQuality();
  tfEditor_->setTransferFunction(study_->scene.tf);
  const QSignalBlocker b(shadeBox_);
  shadeBox_->setChecked(study_->scene.tf.shade);
  sceneChanged();
}

picking::TransferFunction MainWindow::transferFunctionInUse() const {
  if (!study_) return {};
  picking::TransferFunction tf = study_->scene.tf;
  const double normalMm = study_->minSpacingMm * sampleDistanceFactor(Quality::Normal);
  tf.sampleDistanceMm = study_->scene.sampleDistanceMm == normalMm ? 0.0 : study_->scene.sampleDistanceMm;
  if (!study_->scene.gradientOpacity) tf.gradientOpacity.points.clear();
  return tf;
}

bool MainWindow::openTransferFunction(const QString& path) {
  if (!study_) {
    statusBar()->showMessage("Open a study first, then its transfer function", 5000);
    return false;
  }
  picking::TransferFunction tf;
  try {
    tf = readTransferFunctionFile(path.toStdString());
  } catch (const std::exception& e) {
    showTransferFunctionError(QString::fromStdString(e.what()));
    return false;
  }
  setTransferFunction(tf);
  statusBar()->showMessage(QString("Transfer function %1 from %2").arg(QString::fromStdString(tf.name), path), 5000);
  return true;
}

bool MainWindow::saveTransferFunction(const QString& path, QString* error) {
  if (!study_) {
    if (error) *error = "no study is open: there is no transfer function to save";
    return false;
  }
  try {
    writeTransferFunctionFile(path.toStdString(), transferFunctionInUse());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  statusBar()->showMessage(QString("Transfer function saved to %1").arg(path), 5000);
  return true;
}

void MainWindow::showTransferFunctionName() {
  const int presets = static_cast<int>(picking::presetNames().size());
  const picking::TransferFunction& tf = study_->scene.tf;
  int index = presetBox_->findText(QString::fromStdString(tf.name));
  if (index >= presets || (index >= 0 && !sameTransferFunction(tf, picking::preset(tf.name)))) index = -1;
  const QSignalBlocker b(presetBox_);
  while (presetBox_->count() > presets) presetBox_->removeItem(presets);
  if (index < 0) {
    presetBox_->addItem(QString("Custom: %1").arg(QString::fromStdString(tf.name)));
    index = presets;
  }
  presetBox_->setCurrentIndex(index);
}

void MainWindow::showQuality() {
  const QSignalBlocker b(qualityBox_);
  while (qualityBox_->count() > kQualityCount) qualityBox_->removeItem(kQualityCount);
  for (int i = 0; i < kQualityCount; ++i)
    if (study_->scene.sampleDistanceMm == study_->minSpacingMm * sampleDistanceFactor(static_cast<Quality>(i))) {
      qualityBox_->setCurrentIndex(i);
      return;
    }
  qualityBox_->addItem(QString("Transfer function's (%1 mm)").arg(study_->scene.sampleDistanceMm, 0, 'g', 4));
  qualityBox_->setCurrentIndex(kQualityCount);
}

void MainWindow::sceneChanged() {
  if (!study_) return;
  dvr_->applyScene(study_->scene);
  lastPick_.reset();  // the same click may now pick something else
}

void MainWindow::setMethod(picking::Method method) {
  const int index = static_cast<int>(std::find(std::begin(kMethods), std::end(kMethods), method) - std::begin(kMethods));
  if (methodBox_->currentIndex() != index) methodBox_->setCurrentIndex(index);
  for (QAction* a : methodActions_->actions())
    if (a->data().toInt() == static_cast<int>(method)) a->setChecked(true);
  lastPick_.reset();
}

void MainWindow::setPickFront(bool front) { frontAction_->setChecked(front); }

void MainWindow::setDvrShown(bool shown) {
  dvr_->setVolumeShown(shown);
  const QSignalBlocker b(hideDvrAction_);
  hideDvrAction_->setChecked(!shown);
  statusBar()->showMessage(shown ? "3D volume shown" : "3D volume hidden: click the same spot or press H to show it", 4000);
}

void MainWindow::clickDvr(const QPointF& logicalPos) { onDvrClicked(logicalPos); }

void MainWindow::onDvrClicked(const QPointF& logicalPos) {
  if (!study_) return;
  picking::Ray ray;
  if (!dvr_->rayAt(logicalPos, ray)) return;
  const picking::Camera camera = cameraFrom(dvr_->renderer());
  const bool sameSpot = lastPick_ && lastPick_->result.hit && sameCamera(camera, lastClickCamera_) &&
                        std::hypot(logicalPos.x() - lastClickPos_.x(), logicalPos.y() - lastClickPos_.y()) <= kSameSpotPx;
  if (!dvr_->volumeShown() || sameSpot) {
    setDvrShown(!dvr_->volumeShown());
    return;
  }
  const picking::Method method = kMethods[methodBox_->currentIndex()];
  const picking::Position position = frontAction_->isChecked() ? picking::Position::Front : picking::Position::Centre;
  PickReport report = pickAllMethods(study_->scene, ray, method, position);
  lastClickPos_ = logicalPos;
  lastClickCamera_ = camera;
  if (report.wysiwyp.profile) profile_->setProfile(*report.wysiwyp.profile, report.markers, report.wysiwyp.sEnter);
  else profile_->clear();
  const QString summary = pickSummary(report);
  pickLabel_->setText("Last pick: " + summary);
  lastPick_ = std::move(report);
  if (!lastPick_->result.hit) {
    statusBar()->showMessage(summary + " - nothing moved", 6000);
    return;
  }
  const core::Vec3 point = lastPick_->result.positionLps;
  dvr_->showSlice(point, dvr_->viewDirection());
  moveCrosshairs(point, nullptr);
  picks_.push_back({QString("P-%1").arg(picks_.size() + 1), point, summary});
}

void MainWindow::moveCrosshairs(const core::Vec3& lps, MprView* except) {
  for (MprView* m : mpr_)
    if (m != except) m->setCrosshair(lps);
}

void MainWindow::applyWindowLevel(double window, double level, MprView* except) {
  for (MprView* m : mpr_)
    if (m != except) m->setWindowLevel(window, level);
  dvr_->setSliceWindowLevel(window, level);
}

void MainWindow::connectPanes() {
  connect(dvr_, &DvrView::clicked, this, &MainWindow::onDvrClicked);
  connect(dvr_, &DvrView::sliceMoved, this, [this](const core::Vec3& p) { moveCrosshairs(p, nullptr); });
  connect(dvr_, &DvrView::maximiseToggled, this, [this] { toggleMaximise(dvr_); });
  for (MprView* m : mpr_) {
    const auto follow = [this, m](const core::Vec3& p) {
      moveCrosshairs(p, m);
      dvr_->moveSliceTo(p);
    };
    connect(m, &MprView::crosshairMoved, this, follow);
    connect(m, &MprView::sliceChanged, this, follow);
    connect(m, &MprView::cursorMoved, this, &MainWindow::onCursorMoved);
    connect(m, &MprView::windowLevelChanged, this, [this, m](double w, double l) { applyWindowLevel(w, l, m); });
    connect(m, &MprView::maximiseToggled, this, [this, m] { toggleMaximise(m); });
  }
}

void MainWindow::onCursorMoved(const core::Vec3& lps, bool inside, std::array<int, 3> ijk, double value) {
  if (!inside) {
    cursorLabel_->setText(QString("LPS %1 mm  (outside the volume)").arg(lpsText(lps)));
    return;
  }
  const bool ct = study_ && study_->data.volume->modality == "CT";
  cursorLabel_->setText(QString("LPS %1 mm  ijk (%2, %3, %4)  %5 %6")
                            .arg(lpsText(lps))
                            .arg(ijk[0]).arg(ijk[1]).arg(ijk[2])
                            .arg(value, 0, 'f', 0)
                            .arg(ct ? "HU" : ""));
}

QString MainWindow::pickStatusText() const { return pickLabel_->text(); }
QString MainWindow::cursorStatusText() const { return cursorLabel_->text(); }

void MainWindow::renderAll() {
  dvr_->render();
  for (MprView* m : mpr_) m->vtkWidget()->renderWindow()->Render();
}

// ---- export and help ------------------------------------------------------------------

bool MainWindow::saveScreenshot(const QString& path, QString* error) {
  renderAll();
  const QImage image = grab().toImage();
  if (image.isNull() || !image.save(path, "PNG")) {
    if (error) *error = QString("cannot write screenshot %1").arg(path);
    return false;
  }
  return true;
}

bool MainWindow::exportPicks(const QString& path, QString* error) const {
  return writeMarkupsFile(path, Markups{picks_, {}, {}}, error);
}

void MainWindow::showHelp() {
  auto* browser = new QTextBrowser;
  browser->setAttribute(Qt::WA_DeleteOnClose);
  browser->setWindowTitle("Sightline - Mouse, Keys and Conventions");
  browser->setHtml(helpHtml());
  browser->resize(720, 760);
  browser->show();
}

void MainWindow::showAbout() {
  QMessageBox::about(this, "About Sightline",
                     QString("<b>Sightline %1</b><p>MPR workstation with visibility-based picking "
                             "(WYSIWYP): click what you see in the 3D view to place a slice through it.</p>")
                         .arg(QApplication::applicationVersion()));
}

}  // namespace ui
