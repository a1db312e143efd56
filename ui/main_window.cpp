#include "ui/main_window.h"

#include <QAction>
#include <QComboBox>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTextBrowser>
#include <QToolBar>
#include <QVTKOpenGLNativeWidget.h>
#include <QVBoxLayout>
#include <vtkRenderWindow.h>
#include <algorithm>

#include "markups/markups_file.h"
#include "ui/click_to_slice.h"
#include "ui/cpr_view.h"
#include "ui/curve_editor.h"
#include "ui/trace_tool.h"
#include "ui/demo_volume.h"
#include "ui/dvr_view.h"
#include "ui/open_series.h"
#include "pacs/servers_file.h"
#include "ui/pacs_cache.h"
#include "ui/pacs_dialog.h"
#include "ui/pacs_store.h"
#include "ui/sr_export.h"
#include "ui/pick_method_choice.h"
#include "ui/help_text.h"
#include "ui/load_worker.h"
#include "ui/measure_tool.h"
#include "ui/measurements_dock.h"
#include "ui/mpr_view.h"
#include "ui/oblique_mpr.h"
#include "ui/picked_plane.h"
#include "ui/slab_panel.h"
#include "ui/profile_plot.h"
#include "ui/recent_folders.h"
#include "ui/rendering_panel.h"
#include "render/window_level.h"

namespace ui {

namespace {
// Contrast vessels, kidneys and bone over a faint body: the demo's anatomy at a glance.
const char* kDemoPreset = "ct-angio";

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
  pickChoice_ = new PickMethodChoice(this);
  buildPanes();
  profile_ = new ProfilePlot;
  rendering_ = new RenderingPanel;
  clickToSlice_ = new ClickToSlice(dvr_, mpr_, profile_, pickChoice_, this);
  measure_ = new MeasureTool(dvr_, mpr_, pickChoice_, this);
  trace_ = new TraceTool(dvr_, this);
  curve_ = new CurveEditor(dvr_, mpr_, this);
  cpr_ = new CprView;
  oblique_ = new ObliqueMpr(mpr_, dvr_, this);
  pickedPlane_ = new PickedPlane(picked_, dvr_, mpr_, this);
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
  mpr_[0] = new MprView(render::PatientPlane::Axial);
  mpr_[1] = new MprView(render::PatientPlane::Coronal);
  mpr_[2] = new MprView(render::PatientPlane::Sagittal);
  auto* grid = new QWidget;
  auto* layout = new QGridLayout(grid);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  // 3D top-left, axial top-right, coronal bottom-left, sagittal bottom-right.
  panes_ = {framed(dvr_), framed(mpr_[0]), framed(mpr_[1]), framed(mpr_[2])};
  for (int i = 0; i < 4; ++i) layout->addWidget(panes_[i], i / 2, i % 2);
  // The picked-plane layout: the 3D view and the picked plane side by side, full height.
  picked_ = new MprView("Picked plane");
  pickedFrame_ = framed(picked_);
  layout->addWidget(pickedFrame_, 0, 1, 2, 1);
  pickedFrame_->hide();
  paneGrid_ = layout;
  setCentralWidget(grid);
}

void MainWindow::setPickedPlaneLayout(bool on) {
  if (maximised_) toggleMaximise(maximised_);
  pickedLayout_ = on;
  paneGrid_->addWidget(panes_[0], 0, 0, on ? 2 : 1, 1);
  for (int i = 1; i < 4; ++i) panes_[i]->setVisible(!on);
  pickedFrame_->setVisible(on);
  const QSignalBlocker b(pickedLayoutAction_);
  pickedLayoutAction_->setChecked(on);
  renderAll();
}

bool MainWindow::slabFromPick(QString* why) {
  const auto& pick = clickToSlice_->lastPick();
  if (!pick) {
    if (why) *why = "slab from pick needs a pick: click the 3D view first";
    return false;
  }
  if (!pickedPlane_->slabFromPick(pick->wysiwyp, why)) return false;
  if (!pickedLayout_) setPickedPlaneLayout(true);
  return true;
}

void MainWindow::toggleMaximise(QWidget* pane) {
  auto it = std::find(panes_.begin(), panes_.end(), pane);
  if (it == panes_.end()) {  // a pane's content: find its frame
    it = std::find_if(panes_.begin(), panes_.end(), [pane](QWidget* f) { return f->isAncestorOf(pane); });
    if (it == panes_.end()) return;
  }
  QWidget* frame = *it;
  maximised_ = maximised_ == frame ? nullptr : frame;
  for (QWidget* f : panes_) f->setVisible(maximised_ ? f == maximised_ : (!pickedLayout_ || f == panes_[0]));
  renderAll();
}

void MainWindow::buildActions() {
  openAction_ = new QAction("&Open DICOM Folder...", this);
  openAction_->setShortcut(QKeySequence::Open);
  connect(openAction_, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, "Open DICOM Folder");
    if (!dir.isEmpty()) openFolder(dir);
  });
  openPacsAction_ = new QAction("Open from &PACS...", this);
  openPacsAction_->setObjectName("openFromPacsAction");
  connect(openPacsAction_, &QAction::triggered, this, [this] {
    auto* dialog = new PacsDialog(QString::fromStdString(pacs::defaultServersPath()), PacsCache::defaultRoot(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &PacsDialog::folderReady, this, [this, dialog](const QString& folder) {
      dialog->close();
      openFolder(folder);
    });
    dialog->show();
  });
  pacsStore_ = new PacsStore(QString::fromStdString(pacs::defaultServersPath()), this);
  hideDvrAction_ = new QAction("&Hide 3D Volume", this);
  hideDvrAction_->setCheckable(true);
  hideDvrAction_->setShortcut(Qt::Key_H);
  hideDvrAction_->setToolTip("Hide the volume rendering to see the slice unobstructed (H)");
  connect(hideDvrAction_, &QAction::toggled, this, [this](bool hidden) { setDvrShown(!hidden); });
  pickedLayoutAction_ = new QAction("Show &Picked Plane", this);
  pickedLayoutAction_->setCheckable(true);
  pickedLayoutAction_->setShortcut(Qt::Key_P);
  pickedLayoutAction_->setToolTip("Read the plane through the last pick in 2D, beside the 3D view (P)");
  pickedLayoutAction_->setEnabled(false);  // until a pick
  connect(pickedLayoutAction_, &QAction::toggled, this, &MainWindow::setPickedPlaneLayout);
  slabFromPickAction_ = new QAction("Slab from Pic&k", this);
  slabFromPickAction_->setShortcut(Qt::Key_B);
  slabFromPickAction_->setToolTip("Widen the picked plane into a slab over all of what the last pick saw, front to back (B)");
  slabFromPickAction_->setEnabled(false);
  connect(slabFromPickAction_, &QAction::triggered, this, [this] {
    QString why;
    if (!slabFromPick(&why)) statusBar()->showMessage(why, 6000);
  });
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction(openAction_);
  recent_ = new RecentFolders(file->addMenu("Open &Recent"), this);
  connect(recent_, &RecentFolders::openRequested, this, &MainWindow::openFolder);
  file->addAction("Open &Demo Study", this, &MainWindow::openDemo);
  file->addAction(openPacsAction_);
  file->addSeparator();
  file->addAction(rendering_->openAction());
  file->addAction(rendering_->saveAction());
  file->addSeparator();
  file->addAction("Save &Screenshot...", this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save Screenshot", "sightline.png", "PNG images (*.png)");
    QString error;
    if (!path.isEmpty() && !saveScreenshot(path, &error)) QMessageBox::warning(this, "Save Screenshot", error);
  }, QKeySequence("Ctrl+Shift+S"));
  file->addAction("Open &Markups (Slicer .mrk.json)...", this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open Markups", QString(), "Slicer markups (*.mrk.json *.json)");
    if (!path.isEmpty()) openMarkups(path);
  }, QKeySequence("Ctrl+Shift+O"));
  file->addAction("&Export Picks (Slicer .mrk.json or DICOM SR)...", this, [this] {
    if (clickToSlice_->picks().empty() && measure_->measurements().empty()) {
      statusBar()->showMessage("No picks or measurements to export yet: click the 3D view first", 5000);
      return;
    }
    const QString path = QFileDialog::getSaveFileName(this, "Export Picks", "picks.mrk.json",
                                                      "Slicer markups (*.mrk.json);;DICOM SR (*.dcm)");
    QString error;
    if (!path.isEmpty() && !exportPicks(path, &error)) QMessageBox::warning(this, "Export Picks", error);
  }, QKeySequence("Ctrl+E"));
  file->addAction("S&tore Picks to PACS...", this, [this] {
    if (clickToSlice_->picks().empty() && measure_->measurements().lines.empty()) {
      statusBar()->showMessage("No picks or rulers to store yet: click the 3D view first", 5000);
      return;
    }
    pacsStore_->chooseServerAndStore([this](const QString& path) {
      if (!series_) throw std::runtime_error("no series open");
      writePicksSr(*series_->data.volume, clickToSlice_->picks(), clickToSlice_->picksHow(),
                   measure_->measurements().lines, path);
    });
  })->setObjectName("storePicksToPacsAction");
  file->addAction("Open C&urve (Slicer .mrk.json)...", this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open Curve", QString(), "Slicer markups (*.mrk.json *.json)");
    if (!path.isEmpty()) openCurve(path);
  });
  file->addAction("Save Cur&ve (Slicer .mrk.json)...", this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save Curve", "curve.mrk.json", "Slicer markups (*.mrk.json)");
    QString error;
    if (!path.isEmpty() && !saveCurve(path, &error)) QMessageBox::warning(this, "Save Curve", error);
  });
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
    if (pickedLayout_) setPickedPlaneLayout(false);
  });
  view->addAction(pickedLayoutAction_);
  view->addAction(slabFromPickAction_);
  view->addAction(oblique_->resetAction());
  view->addAction(oblique_->outlinesAction());
  QMenu* wl = view->addMenu("&Window/Level");
  for (const render::WindowLevelPreset& p : render::ctWindowLevelPresets()) {
    const render::WindowLevel v = p.windowLevel;
    wl->addAction(QString("%1 (W %2, L %3)").arg(QString::fromStdString(p.name)).arg(v.window).arg(v.level), this,
                  [this, v] { applyWindowLevel(v.window, v.level, nullptr); });
  }

  QMenu* pickMenu = menuBar()->addMenu("&Pick");
  pickMenu->addActions(pickChoice_->methodActions());
  pickMenu->addSeparator();
  pickMenu->addAction(pickChoice_->frontAction());
  pickMenu->addAction("&Clear Picks", this, [this] {
    clickToSlice_->clearPicks();
    statusBar()->showMessage("Picks cleared", 3000);
  });

  QMenu* measureMenu = menuBar()->addMenu("&Measure");
  measureMenu->addAction(measure_->rulerAction());
  measureMenu->addAction(measure_->angleAction());
  measureMenu->addAction(measure_->centreAction());
  measureMenu->addSeparator();
  measureMenu->addAction("Clear &Measurements", measure_, &MeasureTool::clear);
  QMenu* traceMenu = menuBar()->addMenu("&Trace");
  traceMenu->addAction(trace_->toolAction());
  traceMenu->addAction(trace_->recentreAction());
  traceMenu->addAction("&Clear Curve", curve_, &CurveEditor::clear);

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
  bar->addWidget(pickChoice_->methodBox());
  bar->addAction(pickChoice_->frontAction());
  bar->addAction(hideDvrAction_);
  bar->addSeparator();
  bar->addAction(measure_->rulerAction());
  bar->addAction(measure_->angleAction());
  bar->addAction(trace_->toolAction());
  bar->addSeparator();
  bar->addAction(pickedLayoutAction_);
  bar->addAction(slabFromPickAction_);
}

void MainWindow::buildDocks() {
  auto* renderingDock = new QDockWidget("Rendering", this);
  renderingDock->setObjectName("renderingDock");
  renderingDock->setWidget(rendering_);
  addDockWidget(Qt::RightDockWidgetArea, renderingDock);

  auto* profileDock = new QDockWidget("Ray Profile", this);
  profileDock->setObjectName("profileDock");
  profileDock->setWidget(profile_);
  addDockWidget(Qt::RightDockWidgetArea, profileDock);
  slabPanel_ = new SlabPanel;
  slabPanel_->addPane("Axial", mpr_[0]);
  slabPanel_->addPane("Coronal", mpr_[1]);
  slabPanel_->addPane("Sagittal", mpr_[2]);
  slabPanel_->addPane("Picked", picked_);
  auto* slabDock = new QDockWidget("Slab", this);
  slabDock->setObjectName("slabDock");
  slabDock->setWidget(slabPanel_);
  addDockWidget(Qt::RightDockWidgetArea, slabDock);
  viewMenu_->addAction(slabDock->toggleViewAction());
  resizeDocks({renderingDock, profileDock}, {320, 520}, Qt::Vertical);
  resizeDocks({renderingDock}, {400}, Qt::Horizontal);

  // The curved MPR beside the 2x2 grid rather than in it: the curve stays visible in 3D and
  // MPR while it is read and dragged (docs/trace.md).
  auto* cprDock = new QDockWidget("Curved MPR", this);
  cprDock->setObjectName("cprDock");
  cprDock->setWidget(cpr_);
  addDockWidget(Qt::LeftDockWidgetArea, cprDock);
  resizeDocks({cprDock}, {420}, Qt::Horizontal);
  cprDock->hide();
  connect(curve_, &CurveEditor::curveChanged, cprDock, [this, cprDock] {
    if (curve_->hasCurve()) cprDock->show();
  });

  viewMenu_->addSeparator();
  viewMenu_->addAction(cprDock->toggleViewAction());
  viewMenu_->addAction(renderingDock->toggleViewAction());
  viewMenu_->addAction(profileDock->toggleViewAction());

  auto* measurementsDock = new MeasurementsDock(measure_, this);
  tabifyDockWidget(profileDock, measurementsDock);
  profileDock->raise();
  viewMenu_->addAction(measurementsDock->toggleViewAction());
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
  // What the loader had to assume (tilt, gaps, 4D...) stays in view while the series is open;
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
              openSeries(volume, label);
              recent_->add(label);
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
  box->setInformativeText(series_ ? "The study already open stays open." : "Use File > Open DICOM Folder to try another.");
  box->setDetailedText(details.isEmpty() ? message : details);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // not exec(): loading must not block, and tests can find and close it
  emit loadFailed(message, details);
}

void MainWindow::setLoadingUi(bool loading) {
  progress_->setVisible(loading);
  cancelButton_->setVisible(loading);
  progress_->setValue(0);
  openAction_->setEnabled(!loading);
}

// The preset is part of opening, so whoever reacts to seriesOpened sees it (and may replace it).
void MainWindow::openDemo() { openSeries(demoVolume(), "Demo study", kDemoPreset); }

void MainWindow::openSeries(std::shared_ptr<const io::Volume> volume, const QString& label,
                           const std::string& presetName) {
  std::shared_ptr<OpenSeries> series = makeOpenSeries(volume, label);  // throws before anything changes
  if (!presetName.empty()) applyPreset(series->scene, presetName);
  series_ = std::move(series);
  clickToSlice_->setSeries(series_);
  measure_->setSeries(series_);
  trace_->setSeries(series_);
  cpr_->setSeries(series_);
  rendering_->setSeries(series_);
  {
    const QSignalBlocker b(hideDvrAction_);
    hideDvrAction_->setChecked(false);
  }
  for (MprView* m : mpr_) m->setVolume(series_->data.image, series_->data.modelToLps, volume);
  picked_->setVolume(series_->data.image, series_->data.modelToLps, volume);
  pickedLayoutAction_->setEnabled(false);  // until a pick in this series
  slabFromPickAction_->setEnabled(false);
  if (pickedLayout_) setPickedPlaneLayout(false);
  dvr_->setSeries(series_);
  const render::WindowLevel wl = mpr_[0]->windowLevel();
  dvr_->setSliceWindowLevel(wl.window, wl.level);
  cpr_->setWindowLevel(wl.window, wl.level);
  curve_->setSeries(series_);  // after the panes have the volume: it draws in them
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
  emit seriesOpened();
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

void MainWindow::setPreset(const std::string& name) { rendering_->setPreset(name); }
void MainWindow::setTransferFunction(const picking::TransferFunction& tf) { rendering_->setTransferFunction(tf); }
picking::TransferFunction MainWindow::transferFunctionInUse() const { return rendering_->transferFunctionInUse(); }
bool MainWindow::openTransferFunction(const QString& path) { return rendering_->openTransferFunction(path); }
bool MainWindow::saveTransferFunction(const QString& path, QString* error) {
  return rendering_->saveTransferFunction(path, error);
}

void MainWindow::sceneChanged() {
  if (!series_) return;
  dvr_->applyScene(series_->scene);
  clickToSlice_->forgetLastPick();  // the same click may now pick something else
  trace_->sceneChanged();
}

void MainWindow::setMethod(picking::Method method) { pickChoice_->setMethod(method); }
void MainWindow::setPickFront(bool front) { pickChoice_->setFront(front); }

void MainWindow::setDvrShown(bool shown) {
  dvr_->setVolumeShown(shown);
  const QSignalBlocker b(hideDvrAction_);
  hideDvrAction_->setChecked(!shown);
  statusBar()->showMessage(shown ? "3D volume shown" : "3D volume hidden: click the same spot or press H to show it", 4000);
}

void MainWindow::clickDvr(const QPointF& logicalPos) { clickToSlice_->click(logicalPos); }
const std::optional<PickReport>& MainWindow::lastPick() const { return clickToSlice_->lastPick(); }

void MainWindow::moveCrosshairs(const core::Vec3& lps, MprView* except) {
  for (MprView* m : mpr_)
    if (m != except) m->setCrosshair(lps);
  if (picked_ != except) picked_->setCrosshair(lps);
}

void MainWindow::applyWindowLevel(double window, double level, MprView* except) {
  for (MprView* m : mpr_)
    if (m != except) m->setWindowLevel(window, level);
  if (picked_ != except) picked_->setWindowLevel(window, level);
  dvr_->setSliceWindowLevel(window, level);
  cpr_->setWindowLevel(window, level);
}

void MainWindow::connectPanes() {
  connect(dvr_, &DvrView::clicked, this, [this](const QPointF& p) {
    if (!measure_->takeDvrClick(p)) clickToSlice_->click(p);  // a ruler's or angle's point is not a slice
  });
  connect(measure_, &MeasureTool::message, statusBar(), &QStatusBar::showMessage);
  connect(measure_, &MeasureTool::focusRequested, this, [this](const core::Vec3& p) {
    moveCrosshairs(p, nullptr);
    dvr_->moveSliceTo(p);
  });
  // One tool at a time: trace mode takes the 3D view's left button, so it would swallow a
  // ruler's clicks there, and a ruler click would end a stroke.
  for (QAction* a : {measure_->rulerAction(), measure_->angleAction()})
    connect(a, &QAction::toggled, this, [this](bool on) {
      if (on) trace_->toolAction()->setChecked(false);
    });
  connect(trace_->toolAction(), &QAction::toggled, this, [this](bool on) {
    if (on) measure_->setKind(MeasureTool::Kind::None);
  });
  connect(clickToSlice_, &ClickToSlice::volumeShownRequested, this, &MainWindow::setDvrShown);
  connect(clickToSlice_, &ClickToSlice::picked, this, [this](const QString& summary) { pickLabel_->setText("Last pick: " + summary); });
  connect(clickToSlice_, &ClickToSlice::message, statusBar(), &QStatusBar::showMessage);
  connect(pickChoice_, &PickMethodChoice::methodChanged, clickToSlice_, &ClickToSlice::forgetLastPick);
  connect(rendering_, &RenderingPanel::sceneChanged, this, &MainWindow::sceneChanged);
  connect(trace_, &TraceTool::message, statusBar(), &QStatusBar::showMessage);
  connect(trace_, &TraceTool::traced, curve_, &CurveEditor::setTracedCurve);
  connect(curve_, &CurveEditor::message, statusBar(), &QStatusBar::showMessage);
  connect(curve_, &CurveEditor::curveChanged, this, [this] { cpr_->setCurve(curve_->controlPoints()); });
  connect(rendering_, &RenderingPanel::message, statusBar(), &QStatusBar::showMessage);
  connect(dvr_, &DvrView::sliceMoved, this, [this](const core::Vec3& p) { moveCrosshairs(p, nullptr); });
  connect(dvr_, &DvrView::maximiseToggled, this, [this] { toggleMaximise(dvr_); });
  connect(clickToSlice_, &ClickToSlice::slicePlaneShown, this, [this] {
    pickedPlane_->follow();
    pickedLayoutAction_->setEnabled(true);
    slabFromPickAction_->setEnabled(clickToSlice_->lastPick() && clickToSlice_->lastPick()->wysiwyp.hit);
  });
  connect(pickedPlane_, &PickedPlane::crosshairMoved, this, [this](const core::Vec3& p) { moveCrosshairs(p, picked_); });
  connect(picked_, &MprView::cursorMoved, this, &MainWindow::onCursorMoved);
  connect(picked_, &MprView::cursorLeft, cursorLabel_, &QLabel::clear);
  connect(picked_, &MprView::windowLevelChanged, this, [this](double w, double l) { applyWindowLevel(w, l, picked_); });
  for (MprView* m : mpr_) {
    const auto follow = [this, m](const core::Vec3& p) {
      moveCrosshairs(p, m);
      dvr_->moveSliceTo(p);
    };
    connect(m, &MprView::crosshairMoved, this, follow);
    connect(m, &MprView::sliceChanged, this, follow);
    connect(m, &MprView::cursorMoved, this, &MainWindow::onCursorMoved);
    connect(m, &MprView::cursorLeft, cursorLabel_, &QLabel::clear);
    connect(m, &MprView::windowLevelChanged, this, [this, m](double w, double l) { applyWindowLevel(w, l, m); });
    connect(m, &MprView::maximiseToggled, this, [this, m] { toggleMaximise(m); });
  }
}

void MainWindow::onCursorMoved(const core::Vec3& lps, bool inside, std::array<int, 3> ijk, double value) {
  if (!inside) {
    cursorLabel_->setText(QString("LPS %1 mm  (outside the volume)").arg(lpsText(lps)));
    return;
  }
  const bool ct = series_ && series_->data.volume->modality == "CT";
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
  if (picked_->isVisible()) picked_->vtkWidget()->renderWindow()->Render();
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
  if (path.endsWith(".dcm", Qt::CaseInsensitive)) {  // DICOM SR (ui/sr_export.h)
    try {
      if (!series_) throw std::runtime_error("no series open");
      writePicksSr(*series_->data.volume, clickToSlice_->picks(), clickToSlice_->picksHow(),
                   measure_->measurements().lines, path);
      return true;
    } catch (const std::exception& e) {
      if (error) *error = QString::fromStdString(e.what());
      return false;
    }
  }
  try {
    markups::Document document = measure_->measurements();
    document.points = clickToSlice_->picks();
    if (curve_->hasCurve()) document.curves.push_back(markups::Curve{"Trace", curve_->controlPoints()});
    markups::writeMarkupsFile(path.toStdString(), document);
    return true;
  } catch (const markups::MarkupsError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool MainWindow::openMarkups(const QString& path) {
  markups::Document document;
  try {
    document = markups::readMarkupsFile(path.toStdString());
  } catch (const markups::MarkupsError& e) {
    statusBar()->showMessage("Could not open: " + QString::fromStdString(e.what()), 10000);
    auto* box = new QMessageBox(QMessageBox::Critical, "Could Not Open Markups", QString::fromStdString(e.what()),
                                QMessageBox::Ok, this);
    box->setObjectName("markupsErrorDialog");
    box->setInformativeText("The picks and measurements are unchanged.");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return false;
  }
  clickToSlice_->addPicks(document.points);
  // One curve is shown and edited at a time: the file's first goes to the curve editor (as
  // Open Curve would), any others are carried with the measurements into the next export.
  markups::Document measurements = document;
  if (!measurements.curves.empty() && series_) {
    curve_->setControlPoints(measurements.curves.front().pointsLps);
    measurements.curves.erase(measurements.curves.begin());
  }
  measure_->addMeasurements(measurements);
  statusBar()->showMessage(QString("Opened %1: %2 points, %3 rulers, %4 angles, %5 curves")
                               .arg(path).arg(document.points.size()).arg(document.lines.size())
                               .arg(document.angles.size()).arg(document.curves.size()), 8000);
  return true;
}

bool MainWindow::openCurve(const QString& path) {
  QString error;
  if (series_ && curve_->open(path, &error)) {
    statusBar()->showMessage(QString("Opened curve %1").arg(path), 5000);
    return true;
  }
  if (!series_) error = "open a series before a curve";
  auto* box = new QMessageBox(QMessageBox::Critical, "Open Curve", error, QMessageBox::Ok, this);
  box->setObjectName("curveErrorDialog");
  box->setInformativeText("The curve shown stays as it was.");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  return false;
}

bool MainWindow::saveCurve(const QString& path, QString* error) const { return curve_->save(path, error); }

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
                             "(WYSIWYP): click what you see in the 3D view to place a slice through it.</p>"
                             "<p>3D view: %2<br>%3</p>")
                         .arg(QApplication::applicationVersion(),
                              QString::fromStdString(render::rendererName(rendererDecision().renderer)),
                              QString::fromStdString(rendererDecision().reason).toHtmlEscaped()));
}

}  // namespace ui
