#include "ui/main_window.h"

#include <QAction>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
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
#include "pacs/servers_file.h"
#include "render/window_level.h"
#include "ui/cuts/crop_box_panes.h"
#include "ui/cuts/cut_tools.h"
#include "ui/document/autosave.h"
#include "ui/document/document_library.h"
#include "ui/document/identity_text.h"
#include "ui/document/report_import.h"
#include "ui/document/session_file.h"
#include "ui/document/study_document.h"
#include "ui/freed_heap.h"
#include "ui/help_text.h"
#include "ui/loading/demo_volume.h"
#include "ui/loading/folder_listing.h"
#include "ui/loading/folder_prefetch.h"
#include "ui/loading/load_worker.h"
#include "ui/loading/open_series.h"
#include "ui/loading/recent_folders.h"
#include "ui/measure/measure_tool.h"
#include "ui/measure/measurements_dock.h"
#include "ui/measure/profile_plot.h"
#include "ui/measure/sr_export.h"
#include "ui/pacs/pacs_cache.h"
#include "ui/pacs/pacs_dialog.h"
#include "ui/pacs/pacs_store.h"
#include "ui/pacs/study_objects.h"
#include "ui/pick/click_to_slice.h"
#include "ui/pick/pick_method_choice.h"
#include "ui/rendering/rendering_panel.h"
#include "ui/rendering/slab_panel.h"
#include "ui/rendering/window_level_dialog.h"
#include "ui/segment/segment_tool.h"
#include "ui/segment/segments_dock.h"
#include "ui/series/series_browser.h"
#include "ui/trace/cpr_view.h"
#include "ui/trace/curve_editor.h"
#include "ui/trace/trace_tool.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"
#include "ui/views/oblique_mpr.h"
#include "ui/views/picked_plane.h"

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
  documents_ = new DocumentLibrary(this);
  autosave_ = new Autosave(
      [this]() -> std::optional<std::pair<std::string, Session>> {
        std::optional<Session> s = currentSession();
        if (!s) return std::nullopt;
        return std::make_pair(document_->key(), std::move(*s));
      },
      this);
  pickChoice_ = new PickMethodChoice(this);
  buildPanes();
  profile_ = new ProfilePlot;
  rendering_ = new RenderingPanel;
  clickToSlice_ = new ClickToSlice(dvr_, mpr_, profile_, pickChoice_, this);
  measure_ = new MeasureTool(dvr_, mpr_, pickChoice_, this);
  segment_ = new SegmentTool(dvr_, {mpr_[0], mpr_[1], mpr_[2], picked_}, this);
  trace_ = new TraceTool(dvr_, this);
  curve_ = new CurveEditor(dvr_, mpr_, this);
  cuts_ = new CutTools(dvr_, this);
  cpr_ = new CprView;
  oblique_ = new ObliqueMpr(mpr_, dvr_, this);
  cropPanes_ = new CropBoxPanes({mpr_[0], mpr_[1], mpr_[2], picked_}, this);  // its filter first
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

MainWindow::~MainWindow() {
  // The tools that draw on the panes go before the panes (~QWidget alone would delete the panes
  // first, made first, and SegmentTool's destructor would reach a deleted DvrView); then the
  // panes (their GL contexts and VTK pipelines), the docks and the open series, so that the heap
  // they freed goes back to the system before another window is made (ui/freed_heap.h).
  for (QObject* tool : std::initializer_list<QObject*>{clickToSlice_, measure_, segment_, trace_, curve_, cuts_, oblique_, pickedPlane_})
    delete tool;
  delete centralWidget();
  qDeleteAll(findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly));
  series_.reset();
  returnFreedHeap();
}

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
  // A maximised pane spans the whole grid (rows and columns), not just its own cell.
  for (int i = 0; i < 4; ++i) {
    QWidget* f = panes_[size_t(i)];
    if (f == maximised_) paneGrid_->addWidget(f, 0, 0, 2, 2);
    else if (i == 0 && pickedLayout_) paneGrid_->addWidget(f, 0, 0, 2, 1);
    else paneGrid_->addWidget(f, i / 2, i % 2);
    f->setVisible(maximised_ ? f == maximised_ : (!pickedLayout_ || f == panes_[0]));
  }
  pickedFrame_->setVisible(!maximised_ && pickedLayout_);
  renderAll();
}

void MainWindow::buildActions() {
  openAction_ = new QAction("&Open DICOM Folder...", this);
  openAction_->setShortcut(QKeySequence::Open);
  connect(openAction_, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, "Open DICOM Folder");
    if (!dir.isEmpty()) openFolder(dir);
  });
  // The study's reports and segmentations open through the Series dock's paths once their series is.
  auto* pending = new PendingObjects(this);
  connect(this, &MainWindow::seriesOpened, pending, [this, pending] {
    pending->seriesOpened(series_->data.volume->identity.studyUid, series_->data.volume->seriesUid);
  });
  connect(this, &MainWindow::loadFailed, pending, &PendingObjects::drop);
  connect(this, &MainWindow::loadCancelled, pending, &PendingObjects::drop);
  connect(pending, &PendingObjects::reportChosen, this, &MainWindow::openMeasurementReport);
  connect(pending, &PendingObjects::segmentationChosen, this, &MainWindow::openSegmentation);
  connect(pending, &PendingObjects::notOpened, this, [this](const QString& m) { statusBar()->showMessage(m, 15000); });
  openPacsAction_ = new QAction("Open from &PACS...", this);
  openPacsAction_->setObjectName("openFromPacsAction");
  connect(openPacsAction_, &QAction::triggered, this, [this, pending] {
    auto* dialog = new PacsDialog(QString::fromStdString(pacs::defaultServersPath()), PacsCache::defaultRoot(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &PacsDialog::folderReady, this,
            [this, dialog, pending](const QString& folder, const std::vector<StudyObject>& objects) {
              dialog->close();
              pending->expect(objects);
              openFolder(folder);
            });
    dialog->show();
  });
  pacsStore_ = new PacsStore(QString::fromStdString(pacs::defaultServersPath()), this);
  hidePatientAction_ = new QAction("Hide &Patient Details", this);
  hidePatientAction_->setObjectName("hidePatientAction");
  hidePatientAction_->setCheckable(true);
  hidePatientAction_->setToolTip("Hide name, ID, birth date, dates and institution in the title and every pane "
                                 "(for screenshots and teaching)");
  connect(hidePatientAction_, &QAction::toggled, this, [this] { showIdentity(); });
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
    if (path.isEmpty()) return;
    if (!saveScreenshot(path, &error)) QMessageBox::warning(this, "Save Screenshot", error);
    else statusBar()->showMessage(QString("Screenshot saved to %1").arg(path), 8000);
  }, QKeySequence("Ctrl+Shift+S"));
  file->addAction("Open &Markups (Slicer .mrk.json)...", this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open Markups", QString(), "Slicer markups (*.mrk.json *.json)");
    if (!path.isEmpty()) openMarkups(path);
  }, QKeySequence("Ctrl+Shift+O"));
  file->addAction(cuts_->openSurfaceAction());
  file->addAction("&Export Picks (Slicer .mrk.json or DICOM SR)...", this, [this] {
    if (clickToSlice_->picks().empty() && measure_->measurements().empty()) {
      statusBar()->showMessage("No picks or measurements to export yet: click the 3D view first", 5000);
      return;
    }
    const QString path = QFileDialog::getSaveFileName(this, "Export Picks", "picks.mrk.json",
                                                      "Slicer markups (*.mrk.json);;DICOM SR (*.dcm)");
    QString error;
    if (path.isEmpty()) return;
    if (!exportPicks(path, &error)) {
      QMessageBox::warning(this, "Export Picks", error);
      return;
    }
    const markups::Document d = markupsOfSeries();
    statusBar()->showMessage(QString("Exported %1 picks, %2 rulers, %3 angles and %4 curves to %5")
                                 .arg(d.points.size()).arg(d.lines.size()).arg(d.angles.size()).arg(d.curves.size()).arg(path),
                             8000);
  }, QKeySequence("Ctrl+E"));
  file->addAction("Open Measurement &Report (DICOM SR)...", this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open Measurement Report", QString(),
                                                      "DICOM structured reports (*.dcm *);;All files (*)");
    if (!path.isEmpty()) openMeasurementReport(path);
  })->setObjectName("openReportAction");
  file->addAction("S&tore Picks to PACS...", this, [this] {
    if (clickToSlice_->picks().empty() && measure_->measurements().lines.empty()) {
      statusBar()->showMessage("No picks or rulers to store yet: click the 3D view first", 5000);
      return;
    }
    pacsStore_->chooseServerAndStore("the picks and rulers as a DICOM SR", "picks-sr.dcm", [this](const QString& path) {
      if (!series_) throw std::runtime_error("no series open");
      const markups::Document d = markupsOfSeries();
      writePicksSr(*series_->data.volume, d.points, clickToSlice_->picksHow(), d.lines, path);
    });
  })->setObjectName("storePicksToPacsAction");
  file->addAction("Export Se&gment (label NRRD, STL or DICOM SEG)...", this, [this] {
    const int row = segment_->selected() >= 0 ? segment_->selected() : segment_->count() - 1;
    if (row < 0) {
      statusBar()->showMessage("No segment to export yet: grow one first (G)", 5000);
      return;
    }
    const QString path = QFileDialog::getSaveFileName(this, "Export Segment", "segment.nrrd",
                                                      "Label map (*.nrrd);;Surface in LPS (*.stl);;DICOM SEG (*.dcm)");
    QString error;
    if (!path.isEmpty() && !segment_->exportSegment(row, path, &error)) QMessageBox::warning(this, "Export Segment", error);
  })->setObjectName("exportSegmentAction");
  file->addAction("Open Segmen&tation (DICOM SEG)...", this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open Segmentation", QString(), "DICOM SEG (*.dcm);;All files (*)");
    if (!path.isEmpty()) openSegmentation(path);
  })->setObjectName("openSegmentationAction");
  file->addAction("Store Se&gment to PACS...", this, [this] {
    // The selected segment (or the only one) as a DICOM SEG referencing the series, stored
    // beside the study's images; it comes back with the study and opens from the Series dock.
    const int row = segment_->selected() >= 0 ? segment_->selected() : (segment_->count() == 1 ? 0 : -1);
    if (row < 0) {
      statusBar()->showMessage("Select the segment to store in the Segments dock first", 5000);
      return;
    }
    pacsStore_->chooseServerAndStore("the segment as a DICOM SEG", "segment-seg.dcm", [this, row](const QString& path) {
      QString error;
      if (!segment_->exportSegment(row, path, &error)) throw std::runtime_error(error.toStdString());
    });
  })->setObjectName("storeSegmentToPacsAction");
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
  file->addAction("Save Sessio&n...", this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Save Session", "session.sightline.json",
                                                      "Sightline sessions (*.json)");
    QString error;
    if (path.isEmpty()) return;
    if (!saveSession(path, &error)) QMessageBox::warning(this, "Save Session", error);
    else QMessageBox::information(this, "Save Session", QString("Session saved to %1").arg(path));
  })->setObjectName("saveSessionAction");
  file->addAction("Open Sess&ion...", this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open Session", QString(), "Sightline sessions (*.json)");
    if (!path.isEmpty()) openSession(path);
  })->setObjectName("openSessionAction");
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu("&Edit");
  edit->addAction(documents_->undoAction());
  edit->addAction(documents_->redoAction());

  QMenu* view = viewMenu_ = menuBar()->addMenu("&View");
  view->addAction(hideDvrAction_);
  view->addAction(hidePatientAction_);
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
  wl->addSeparator();
  wl->addAction("&Set Window/Level...", this, [this] {
    if (!series_) return;
    auto* dialog = new WindowLevelDialog(mpr_[0]->windowLevel(), series_->data.volume->modality == "CT" ? "HU" : "", this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
      const render::WindowLevel v = dialog->windowLevel();
      applyWindowLevel(v.window, v.level, nullptr);
    });
    dialog->open();
  }, QKeySequence("Ctrl+L"))->setObjectName("setWindowLevelAction");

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
  QMenu* segmentMenu = menuBar()->addMenu("&Segment");
  segmentMenu->addAction(segment_->growAction());
  segmentMenu->addAction(segment_->paintAction());
  segmentMenu->addAction(segment_->eraseAction());

  QMenu* cutMenu = menuBar()->addMenu("&Cut");
  for (QAction* a : {cuts_->cropBoxAction(), cuts_->clipFrontAction(), cuts_->scissorsAction(), cuts_->clearCutsAction()})
    cutMenu->addAction(a);

  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&Mouse, Keys and Conventions", this, &MainWindow::showHelp, QKeySequence::HelpContents);
  help->addAction("&About Sightline", this, &MainWindow::showAbout);
}

void MainWindow::buildToolBar() {
  QToolBar* bar = addToolBar("Main");
  bar->setObjectName("mainToolBar");
  bar->setMovable(false);
  // Short button texts so that the toolbar fits a 1100 px window; the menus keep the full
  // names and the tooltips say what each does.
  openAction_->setIconText("Open");
  pickChoice_->frontAction()->setIconText("Front");
  hideDvrAction_->setIconText("Hide 3D");
  pickedLayoutAction_->setIconText("Picked Plane");
  slabFromPickAction_->setIconText("Slab");
  bar->addAction(openAction_);
  bar->addSeparator();
  bar->addWidget(new QLabel(" Pick: "));  // "Pick: visible structure"
  bar->addWidget(pickChoice_->methodBox());
  bar->addAction(pickChoice_->frontAction());
  bar->addAction(hideDvrAction_);
  bar->addSeparator();
  bar->addAction(measure_->rulerAction());
  bar->addAction(measure_->angleAction());
  bar->addAction(trace_->toolAction());
  bar->addAction(segment_->growAction());
  bar->addAction(segment_->paintAction());
  bar->addAction(segment_->eraseAction());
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
  auto* cutsDock = new QDockWidget("Cuts and Surfaces", this);
  cutsDock->setObjectName("cutsDock");
  cutsDock->setWidget(cuts_->panel());
  addDockWidget(Qt::RightDockWidgetArea, cutsDock);
  tabifyDockWidget(slabDock, cutsDock);
  slabDock->raise();
  viewMenu_->addAction(cutsDock->toggleViewAction());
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

  seriesBrowser_ = new SeriesBrowser(this);
  addDockWidget(Qt::LeftDockWidgetArea, seriesBrowser_);
  resizeDocks({seriesBrowser_}, {360}, Qt::Horizontal);
  seriesBrowser_->hide();  // shown once a folder with a study is open
  viewMenu_->addAction(seriesBrowser_->toggleViewAction());
  connect(seriesBrowser_, &SeriesBrowser::seriesChosen, this, [this](const io::SeriesInfo& s, const QString& folder) {
    if (loader_->busy()) {
      statusBar()->showMessage("Still loading; cancel first to open another series", 5000);
      return;
    }
    setLoadingUi(true);
    loader_->load(s, folder);  // the folder was scanned already
  });
  connect(seriesBrowser_, &SeriesBrowser::reportChosen, this, &MainWindow::openMeasurementReport);
  connect(seriesBrowser_, &SeriesBrowser::segmentationChosen, this, &MainWindow::openSegmentation);

  auto* measurementsDock = new MeasurementsDock(measure_, this);
  tabifyDockWidget(profileDock, measurementsDock);
  profileDock->raise();
  viewMenu_->addAction(measurementsDock->toggleViewAction());
  auto* segmentsDock = new SegmentsDock(segment_, this);
  tabifyDockWidget(measurementsDock, segmentsDock);
  profileDock->raise();
  viewMenu_->addAction(segmentsDock->toggleViewAction());
  connect(segment_, &SegmentTool::segmentsChanged, segmentsDock, [this, segmentsDock] {
    if (segment_->count() > 0 && segment_->mode() != SegmentTool::Mode::None) segmentsDock->raise();
  });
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
  warningsLabel_->setTextFormat(Qt::RichText);  // the warnings themselves are escaped
  warningsLabel_->setMaximumWidth(640);
  connect(warningsLabel_, &QLabel::linkActivated, this, [this] {
    auto* box = new QMessageBox(QMessageBox::Warning, "Load Warnings", "What the loader had to assume for this series:",
                                QMessageBox::Close, this);
    box->setObjectName("loadWarningsDialog");
    box->setInformativeText(warningsLabel_->toolTip());
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  });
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
  connect(loader_, &LoadWorker::listed, this, [this](const QString& folder, const StudyListing& listing) {
    seriesBrowser_->setStudy(folder, listing);
    if (listing.series.size() + listing.objects.size() > 1) seriesBrowser_->show();
  });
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
    pendingSession_.reset();
    pendingSeriesUid_.clear();
    statusBar()->showMessage("Loading cancelled; the open study is unchanged", 5000);
    emit loadCancelled();
  });
}

bool MainWindow::loading() const { return loader_->busy(); }

void MainWindow::setFolderPrefetch(std::unique_ptr<FolderPrefetch> prefetch) { loader_->setPrefetch(std::move(prefetch)); }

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
  size_t chosen = largestSeries(series);
  if (!pendingSeriesUid_.isEmpty()) {  // a session names its series
    const QString uid = pendingSeriesUid_;
    pendingSeriesUid_.clear();
    const auto it = std::find_if(series.begin(), series.end(),
                                 [&uid](const io::SeriesInfo& s) { return QString::fromStdString(s.uid) == uid; });
    if (it == series.end()) {
      setLoadingUi(false);
      pendingSession_.reset();
      showLoadError(QString("the session's series %1 is not in %2").arg(untrustedText(uid.toStdString()), path), path);
      return;
    }
    loader_->load(*it, path);
    return;
  }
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
  pendingSession_.reset();
  pendingSeriesUid_.clear();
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
  if (!loading) loadingCursor_.reset();
  else if (!loadingCursor_) loadingCursor_.emplace(Qt::BusyCursor);
  progress_->setVisible(loading);
  cancelButton_->setVisible(loading);
  progress_->setValue(0);
  openAction_->setEnabled(!loading);
}

// The preset is part of opening, so whoever reacts to seriesOpened sees it (and may replace it).
void MainWindow::openDemo() { openSeries(demoVolume(), "Demo study", kDemoPreset); }

void MainWindow::openSeries(std::shared_ptr<const io::Volume> volume, const QString& label,
                           const std::string& presetName) {
  const BusyCursor busy;  // the panes, the histogram and the first 3D frame (VTK's tables) are built here
  std::shared_ptr<OpenSeries> series = makeOpenSeries(volume, label);  // throws before anything changes
  series->data.rayCastTables = loader_->takeRayCastTables();  // a start-up prefetch's (only if for these voxels)
  // The tools below redraw the 3D view as they take the series; it draws once, at renderAll.
  std::unique_ptr<DvrView, void (*)(DvrView*)> oneDvrFrame(dvr_, [](DvrView* v) { v->holdRenders(false); });
  dvr_->holdRenders(true);
  if (!presetName.empty()) applyPreset(series->scene, presetName);
  // Another series of the open study keeps the window/level chosen for the study.
  const bool sameStudy = series_ && document_ && documentKey(volume->identity, label) == document_->key();
  const render::WindowLevel studyWindowLevel = mpr_[0]->windowLevel();
  series_ = std::move(series);
  // The study's document: the same study (another series of it, or opened again) keeps its
  // picks, measurements and curve; another study has its own, and nothing of this one shows.
  document_ = documents_->open(volume->identity, label);
  // First: the CPU ray caster's shading normals are computed on a worker while the rest is set up.
  dvr_->setSeries(series_);
  clickToSlice_->setSeries(series_);
  clickToSlice_->setDocument(document_);
  measure_->setSeries(series_);
  measure_->setDocument(document_);
  segment_->setSeries(series_);
  segment_->setDocument(document_);
  trace_->setSeries(series_);
  cpr_->setSeries(series_);
  rendering_->setSeries(series_);
  {
    const QSignalBlocker b(hideDvrAction_);
    hideDvrAction_->setChecked(false);
  }
  for (MprView* m : mpr_) m->setVolume(series_->data.image, series_->data.modelToLps, volume);
  picked_->setVolume(series_->data.image, series_->data.modelToLps, volume);
  if (sameStudy) applyWindowLevel(studyWindowLevel.window, studyWindowLevel.level, nullptr);
  if (label == "Demo study") seriesBrowser_->clearStudy();
  seriesBrowser_->setCurrent(volume->seriesUid);
  pickedLayoutAction_->setEnabled(false);  // until a pick in this series
  slabFromPickAction_->setEnabled(false);
  if (pickedLayout_) setPickedPlaneLayout(false);
  openDocumentViews();
  connect(document_, &StudyDocument::changed, autosave_, &Autosave::schedule, Qt::UniqueConnection);
  const render::WindowLevel wl = mpr_[0]->windowLevel();
  dvr_->setSliceWindowLevel(wl.window, wl.level);
  cpr_->setWindowLevel(wl.window, wl.level);
  curve_->setSeries(series_);  // after the panes have the volume: it draws in them
  curve_->setDocument(document_);
  cuts_->setSeries(series_);
  cuts_->setDocument(document_);
  cropPanes_->setSeries(series_);
  cropPanes_->setDocument(document_);
  showIdentity();
  const core::Grid& g = volume->grid;
  pickLabel_->setText(QString("%1: %2 x %3 x %4 voxels of %5 x %6 x %7 mm. Click the 3D view to place a slice.")
                          .arg(untrustedText(volume->description.empty() ? volume->modality : volume->description))
                          .arg(g.dims[0]).arg(g.dims[1]).arg(g.dims[2])
                          .arg(g.spacingMm[0], 0, 'g', 3).arg(g.spacingMm[1], 0, 'g', 3).arg(g.spacingMm[2], 0, 'g', 3));
  QStringList warnings;
  for (const std::string& w : volume->warnings) warnings << untrustedText(w);
  // The first warning in view without hovering; all of them in the tooltip and behind "all".
  if (!warnings.isEmpty()) {
    const QString first = warnings.front().size() > 90 ? warnings.front().left(87) + "..." : warnings.front();
    warningsLabel_->setText((warnings.size() == 1 ? QString("1 load warning: ") : QString("%1 load warnings: ").arg(warnings.size())) +
                            first.toHtmlEscaped() + " <a href=\"all\" style=\"color: #f0c060;\">all</a>");
  }
  warningsLabel_->setToolTip("The loader warned:\n" + warnings.join("\n"));
  warningsLabel_->setVisible(!warnings.isEmpty());
  if (!warnings.isEmpty()) statusBar()->showMessage("warning: " + warnings.front(), 10000);
  renderAll();
  oneDvrFrame.reset();  // the first 3D image of the series
  if (pendingSession_) {
    const std::unique_ptr<Session> session = std::move(pendingSession_);
    restoreOffered_.insert(document_->key());  // the session is what the reader asked for
    const io::StudyIdentity& id = volume->identity;
    const bool otherPatient = session->identity.patientId != id.patientId;
    const bool otherFrame = session->identity.frameOfReferenceUid != id.frameOfReferenceUid;
    if (otherPatient || otherFrame) {
      refuse("sessionMismatchDialog", "Session Not for This Study",
             otherPatient ? QString("The session was saved on %1; the series opened is %2.")
                                .arg(patientNamed(session->identity.patientName, session->identity.patientId),
                                     patientNamed(id.patientName, id.patientId))
                          : QString("The session is in Frame of Reference %1; the series opened is in %2.")
                                .arg(untrustedText(session->identity.frameOfReferenceUid),
                                     untrustedText(id.frameOfReferenceUid)),
             "The session was not applied.");
    } else {
      applySession(*session, "Open Session");
      statusBar()->showMessage("Session opened", 6000);
    }
  } else {
    offerRestore();
  }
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

// ---- the document's rendering, slabs and oblique planes ---------------------------------

std::array<MprView*, 4> MainWindow::slabPanes() const { return {mpr_[0], mpr_[1], mpr_[2], picked_}; }

void MainWindow::openDocumentViews() {
  disconnect(documentConnection_);
  if (!document_->state().rendering) {
    // The study's first series: what it opens with is the document's start (no step).
    DocumentState start = document_->state();
    start.rendering = rendering_->choice();
    start.slabs = {};
    start.oblique = render::ObliqueFrame();
    document_->initialise(start);
  }
  documentConnection_ = connect(document_, &StudyDocument::changed, this, &MainWindow::applyDocumentViews);
  applyDocumentViews();
}

void MainWindow::applyDocumentViews() {
  if (!document_ || !series_) return;
  const DocumentState& s = document_->state();
  applyingDocument_ = true;
  if (s.rendering && *s.rendering != rendering_->choice()) rendering_->apply(*s.rendering);
  const std::array<MprView*, 4> panes = slabPanes();
  for (size_t i = 0; i < panes.size(); ++i)
    if (panes[i]->slab() != s.slabs[i]) panes[i]->setSlab(s.slabs[i]);
  if (oblique_->frame() != s.oblique) oblique_->setFrame(s.oblique);
  applyingDocument_ = false;
}

void MainWindow::recordViews(const QString& what) {
  if (applyingDocument_ || !document_ || !series_) return;
  DocumentState next = document_->state();
  next.rendering = rendering_->choice();
  const std::array<MprView*, 4> panes = slabPanes();
  for (size_t i = 0; i < panes.size(); ++i) next.slabs[i] = panes[i]->slab();
  next.oblique = oblique_->frame();
  if (document_->inGesture()) document_->updateGesture(next);
  else document_->change(next, what);
}

void MainWindow::sceneChanged(bool interactive) {
  if (!series_) return;
  dvr_->applyScene(series_->scene, interactive ? DvrView::Redraw::Interactive : DvrView::Redraw::Still);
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

void MainWindow::applyWindowLevel(double window, double level, MprView* except, bool interactive) {
  autosave_->schedule();
  for (MprView* m : mpr_)
    if (m != except) m->setWindowLevel(window, level);
  if (picked_ != except) picked_->setWindowLevel(window, level);
  dvr_->setSliceWindowLevel(window, level, interactive ? DvrView::Redraw::Interactive : DvrView::Redraw::Still);
  cpr_->setWindowLevel(window, level);
}

void MainWindow::connectPanes() {
  connect(dvr_, &DvrView::clicked, this, [this](const QPointF& p) {
    // a segment's grow, a ruler's or angle's point is not a slice
    if (!segment_->takeDvrClick(p) && !measure_->takeDvrClick(p)) clickToSlice_->click(p);
  });
  connect(segment_, &SegmentTool::message, statusBar(), &QStatusBar::showMessage);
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
    if (on) segment_->setMode(SegmentTool::Mode::None);
  });
  // Segment mode takes left clicks and drags too: one of the three tools at a time.
  for (QAction* a : {segment_->growAction(), segment_->paintAction(), segment_->eraseAction()})
    connect(a, &QAction::toggled, this, [this](bool on) {
      if (!on) return;
      measure_->setKind(MeasureTool::Kind::None);
      trace_->toolAction()->setChecked(false);
    });
  for (QAction* a : {measure_->rulerAction(), measure_->angleAction()})
    connect(a, &QAction::toggled, this, [this](bool on) {
      if (on) segment_->setMode(SegmentTool::Mode::None);
    });
  connect(clickToSlice_, &ClickToSlice::volumeShownRequested, this, &MainWindow::setDvrShown);
  connect(clickToSlice_, &ClickToSlice::picked, this, [this](const QString& summary) {
    pickLabel_->setText("Last pick: " + summary);
    pickLabel_->setToolTip(clickToSlice_->lastPick() ? pickDetails(*clickToSlice_->lastPick()) : QString());
  });
  connect(clickToSlice_, &ClickToSlice::message, statusBar(), &QStatusBar::showMessage);
  connect(pickChoice_, &PickMethodChoice::methodChanged, clickToSlice_, &ClickToSlice::forgetLastPick);
  connect(rendering_, &RenderingPanel::sceneChanged, this, &MainWindow::sceneChanged);
  connect(cuts_, &CutTools::sceneChanged, this, [this] { sceneChanged(); });
  connect(segment_, &SegmentTool::surfacesChanged, cuts_,
          [this] { cuts_->setSegmentSurfaces(segment_->series(), segment_->sceneSurfaces()); });
  connect(cuts_, &CutTools::message, statusBar(), &QStatusBar::showMessage);
  // Rendering, slab and oblique changes are steps of the study's document; a drag is one.
  connect(rendering_, &RenderingPanel::edited, this, &MainWindow::recordViews);
  connect(rendering_, &RenderingPanel::editStarted, this, [this] {
    if (document_) document_->beginGesture();
  });
  connect(rendering_, &RenderingPanel::editFinished, this, [this](const QString& what) {
    dvr_->refine();  // the drag's last frame at full quality at once
    if (document_) document_->endGesture(what);
  });
  for (MprView* pane : slabPanes())
    connect(pane, &MprView::slabChanged, this, [this] { recordViews("Slab"); });
  connect(oblique_, &ObliqueMpr::rotated, this,
          [this] { recordViews(oblique_->frame().oblique() ? "Rotate Planes" : "Reset Planes"); });
  connect(oblique_, &ObliqueMpr::dragStarted, this, [this] {
    if (document_) document_->beginGesture();
  });
  connect(oblique_, &ObliqueMpr::dragFinished, this, [this] {
    if (document_) document_->endGesture("Rotate Planes");
  });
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
  connect(picked_, &MprView::windowLevelChanged, this, [this](double w, double l) { applyWindowLevel(w, l, picked_, true); });
  for (MprView* m : mpr_) {
    const auto follow = [this, m](const core::Vec3& p) {
      moveCrosshairs(p, m);
      dvr_->moveSliceTo(p);
    };
    connect(m, &MprView::crosshairMoved, this, follow);
    connect(m, &MprView::sliceChanged, this, follow);
    connect(m, &MprView::cursorMoved, this, &MainWindow::onCursorMoved);
    connect(m, &MprView::cursorLeft, cursorLabel_, &QLabel::clear);
    connect(m, &MprView::windowLevelChanged, this, [this, m](double w, double l) { applyWindowLevel(w, l, m, true); });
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

void MainWindow::showIdentity() {
  if (!series_) {
    setWindowTitle("Sightline");
    return;
  }
  const bool hide = hidePatientAction_->isChecked();
  const io::Volume& v = *series_->data.volume;
  setWindowTitle(ui::windowTitle(v.identity, v.description, hide));
  const std::string patientText = patientLines(v.identity, hide).join("\n").toStdString();
  const std::string studyText =
      (studyLines(v.identity, v.description, v.modality, hide) + geometryNotes(v.grid, v.interpolatedSlices))
          .join("\n")
          .toStdString();
  for (MprView* m : mpr_) m->setAnnotations(patientText, studyText);
  picked_->setAnnotations(patientText, studyText);
  dvr_->setAnnotations(patientText, studyText);
  dvr_->render();
}

void MainWindow::renderAll() {
  dvr_->renderStill();  // a screenshot never keeps an edit's coarse frame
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

markups::Document MainWindow::markupsOfSeries() const {
  if (!series_ || !document_) return {};
  const io::StudyIdentity& id = series_->data.volume->identity;
  markups::Document d = markupsIn(document_->state(), id.frameOfReferenceUid);
  d.provenance = {id.patientId, id.patientName, id.studyUid, id.frameOfReferenceUid};
  return d;
}

bool MainWindow::exportPicks(const QString& path, QString* error) const {
  // What is exported is what this series shows: the open study's markups in its Frame of
  // Reference, bound to its patient and study (markups::Provenance, the SR's own header).
  const markups::Document d = markupsOfSeries();
  if (path.endsWith(".dcm", Qt::CaseInsensitive)) {  // DICOM SR (ui/measure/sr_export.h)
    try {
      if (!series_) throw std::runtime_error("no series open");
      writePicksSr(*series_->data.volume, d.points, clickToSlice_->picksHow(), d.lines, path);
      return true;
    } catch (const std::exception& e) {
      if (error) *error = QString::fromStdString(e.what());
      return false;
    }
  }
  try {
    if (!series_) throw markups::MarkupsError("no series open");
    markups::writeMarkupsFile(path.toStdString(), d);
    return true;
  } catch (const markups::MarkupsError& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void MainWindow::refuse(const QString& objectName, const QString& title, const QString& text, const QString& info) {
  statusBar()->showMessage(text, 10000);
  auto* box = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, this);
  box->setObjectName(objectName);
  box->setInformativeText(info);
  box->setTextFormat(Qt::PlainText);  // names and UIDs from files are text, never markup
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  emit refused(text);
}

bool MainWindow::openMarkups(const QString& path) {
  markups::Document document;
  try {
    if (!series_ || !document_) throw markups::MarkupsError("open a study before its markups");
    document = markups::readMarkupsFile(path.toStdString());
  } catch (const markups::MarkupsError& e) {
    refuse("markupsErrorDialog", "Could Not Open Markups", "Could not open: " + untrustedText(e.what()),
           "The picks and measurements are unchanged.");
    return false;
  }
  // Markups made on another patient or in another Frame of Reference are refused, never
  // drawn: their positions mean nothing on these images.
  const io::StudyIdentity& id = series_->data.volume->identity;
  const markups::Provenance& p = document.provenance;
  const bool otherPatient = !p.patientId.empty() && p.patientId != id.patientId;
  const bool otherFrame = !p.frameOfReferenceUid.empty() && p.frameOfReferenceUid != id.frameOfReferenceUid;
  if (otherPatient || otherFrame) {
    const QString why =
        otherPatient ? QString("These markups were made on %1; the open study is %2.")
                           .arg(patientNamed(p.patientName, p.patientId), patientNamed(id.patientName, id.patientId))
                     : QString("These markups are in Frame of Reference %1; the open series is in %2.")
                           .arg(untrustedText(p.frameOfReferenceUid),
                                id.frameOfReferenceUid.empty() ? QString("none") : untrustedText(id.frameOfReferenceUid));
    refuse("markupsMismatchDialog", "Markups Not for This Study", QString("Refused %1. %2").arg(path, why),
           "Nothing was added. Open the study they were made on first.");
    return false;
  }
  // One undoable step. Positions take this series' Frame of Reference when the file names none.
  DocumentState next = document_->state();
  const std::string frame = id.frameOfReferenceUid;
  const auto bind = [&frame](std::string& placedIn) {
    if (placedIn.empty()) placedIn = frame;
  };
  for (markups::Point point : document.points) {
    bind(point.frameOfReferenceUid);
    next.picksHow.resize(next.picks.size(), PickHow{"imported", "file"});
    next.picks.push_back(point);
    next.picksHow.push_back({"imported", "file"});
  }
  for (markups::Line line : document.lines) {
    bind(line.frameOfReferenceUid);
    next.lines.push_back(line);
  }
  for (markups::Angle angle : document.angles) {
    bind(angle.frameOfReferenceUid);
    next.angles.push_back(angle);
  }
  // One curve is shown and edited at a time: the file's first becomes it (as Open Curve would),
  // any others are carried into the next export.
  for (size_t i = 0; i < document.curves.size(); ++i) {
    markups::Curve curve = document.curves[i];
    bind(curve.frameOfReferenceUid);
    if (i == 0) {
      next.curve = curve.pointsLps;
      next.curveFrameOfReference = curve.frameOfReferenceUid;
    } else {
      next.otherCurves.push_back(curve);
    }
  }
  document_->change(next, "Open Markups");
  statusBar()->showMessage(QString("Opened %1: %2 points, %3 rulers, %4 angles, %5 curves")
                               .arg(path).arg(document.points.size()).arg(document.lines.size())
                               .arg(document.angles.size()).arg(document.curves.size()), 8000);
  return true;
}

bool MainWindow::openMeasurementReport(const QString& path) {
  if (!series_ || !document_ || series_->data.volume->sourceFiles.empty()) {
    refuse("reportRefusedDialog", "Could Not Open Measurement Report",
           series_ ? "The open series is not a DICOM series: a measurement report needs its images."
                   : "Open the study the report belongs to first.",
           "Nothing was added.");
    return false;
  }
  const io::Volume& volume = *series_->data.volume;
  pacs::MeasurementReport report;
  try {
    report = pacs::readMeasurementReport(path.toStdString(), volume.sourceFiles);
  } catch (const std::exception& e) {
    // Another patient, study or Frame of Reference, an image not in the series, not an SR.
    refuse("reportRefusedDialog", "Measurement Report Refused", untrustedText(e.what()),
           "Nothing was added to the open study.");
    return false;
  }
  const ReportImport added = withReport(document_->state(), report, volume.identity.frameOfReferenceUid);
  document_->change(added.state, "Open Measurement Report");
  QString text = QString("Opened %1: %2 points, %3 rulers, %4 angles, %5 curves")
                     .arg(path).arg(added.points).arg(added.rulers).arg(added.angles).arg(added.curves);
  if (added.skipped) text += QString("; %1 shapes with no markup here (polygons, circles, ellipses) not shown").arg(added.skipped);
  if (added.already) text += QString("; %1 already in the study, not added again").arg(added.already);
  statusBar()->showMessage(text, 10000);
  return true;
}

bool MainWindow::openSegmentation(const QString& path) {
  QString error, mismatch;
  if (segment_->openSegmentation(path, &error, &mismatch)) return true;
  if (!mismatch.isEmpty())
    refuse("segmentationMismatchDialog", "Segmentation Not for This Study", QString("Refused %1. %2").arg(path, mismatch),
           "Nothing was added. Open the study it was made on first.");
  else
    refuse("segmentationErrorDialog", "Could Not Open Segmentation", "Could not open: " + error,
           "The segments are unchanged.");
  return false;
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
  // One help window, raised again by F1; Close and Escape close it.
  if (!help_) {
    help_ = new QDialog(this);
    help_->setObjectName("helpDialog");
    help_->setWindowTitle("Sightline - Mouse, Keys and Conventions");
    auto* layout = new QVBoxLayout(help_);
    auto* browser = new QTextBrowser;
    browser->setHtml(helpHtml());
    layout->addWidget(browser);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, help_, &QDialog::close);
    layout->addWidget(buttons);
    help_->resize(720, 760);
  }
  help_->show();
  help_->raise();
  help_->activateWindow();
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
