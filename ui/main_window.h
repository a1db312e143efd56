// The workstation window: the 3D view and the axial, coronal and sagittal MPR panes in a
// 2x2 grid (double-click maximises a pane and back), the rendering and ray-profile docks,
// menus, toolbar, status bar and loading. It wires the parts that hold the behaviour:
// ClickToSlice (the pick flow), RenderingPanel (the scene's TF, quality, blend, shading),
// PickMethodChoice and RecentFolders. docs/ui.md is the user manual.
#pragma once
#include <QMainWindow>
#include <QPointF>
#include <array>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/series.h"
#include "markups/markups.h"
#include "picking/ray.h"
#include "picking/transfer_function.h"
#include "render/mpr_geometry.h"
#include "ui/busy_cursor.h"
#include "ui/pick/pick_report.h"

class QAction;
class QDialog;
class QGridLayout;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;

namespace ui {

struct OpenSeries;
class ClickToSlice;
class Autosave;
class DocumentLibrary;
class StudyDocument;
struct Session;
class CprView;
class CurveEditor;
class CutTools;
class CropBoxPanes;
class TraceTool;
class DvrView;
class FolderPrefetch;
class LoadWorker;
class MeasureTool;
class MprView;
class PacsStore;
class ObliqueMpr;
class PickedPlane;
class PickMethodChoice;
class SeriesBrowser;
class SlabPanel;
class ProfilePlot;
class RecentFolders;
class RenderingPanel;
class SegmentTool;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Loading. openFolder works in the background and replaces the open series only on
  // success; openSeries and openDemo replace it at once.
  void openFolder(const QString& path);
  // presetName: the transfer function to open with instead of the modality's default.
  void openSeries(std::shared_ptr<const io::Volume> volume, const QString& label, const std::string& presetName = {});
  void openDemo();
  bool loading() const;
  // For scripted starts: take the series with the most images instead of asking.
  void setChooseSeriesAutomatically(bool automatic) { chooseSeriesAutomatically_ = automatic; }
  // What app/gui/main.cpp began reading before the window existed (ui/loading/folder_prefetch):
  // the first openFolder of that folder takes it instead of reading the folder again.
  void setFolderPrefetch(std::unique_ptr<FolderPrefetch> prefetch);

  // Click-to-slice, exactly as a click at logicalPos (Qt logical pixels) in the 3D view.
  void clickDvr(const QPointF& logicalPos);
  void setDvrShown(bool shown);
  const std::optional<PickReport>& lastPick() const;

  void setMethod(picking::Method method);
  void setPickFront(bool front);
  void setPreset(const std::string& name);
  // Any transfer function: what the DVR shows and picks. As in sightline-cli, its own
  // sample distance (if any) replaces the scene's, and its gradient opacity (if any) is on.
  void setTransferFunction(const picking::TransferFunction& tf);
  // The transfer function in use as a file holds it: the scene's TF with the editor's and
  // the shading box's changes, the scene's sample distance unless it is the series's normal
  // quality (which sightline-cli uses by default), gradient opacity only when on.
  picking::TransferFunction transferFunctionInUse() const;

  // Transfer-function files (ui/rendering/tf_file.h). Opening applies the file like a preset; a bad
  // file opens the error dialog (objectName tfErrorDialog), keeps the TF in use and returns
  // false. Both need an open series.
  bool openTransferFunction(const QString& path);
  bool saveTransferFunction(const QString& path, QString* error);

  // Traced curves (docs/trace.md) as Slicer Curve markups. A bad file opens the error dialog
  // (objectName curveErrorDialog), keeps the curve and returns false.
  bool openCurve(const QString& path);
  bool saveCurve(const QString& path, QString* error) const;
  TraceTool* traceTool() const { return trace_; }
  CurveEditor* curveEditor() const { return curve_; }
  CprView* cprView() const { return cpr_; }
  // Crop box, clip in front of the slice, scissors and surfaces (ui/cuts/cut_tools.h).
  CutTools* cutTools() const { return cuts_; }
  CropBoxPanes* cropBoxPanes() const { return cropPanes_; }

  bool saveScreenshot(const QString& path, QString* error);
  // File > Export Picks: the picks, rulers, angles and curves on this series as one Slicer
  // markups file (with its provenance) or a DICOM SR.
  bool exportPicks(const QString& path, QString* error) const;
  // File > Open Markups: adds the file's points to the picks, its rulers and angles to the
  // measurements, and shows its first curve in the curve editor (others are kept for export),
  // as one undoable step. A file that cannot be read (not Slicer markups, another coordinate
  // system, ...) opens the error dialog (objectName markupsErrorDialog); one made on another
  // patient or in another Frame of Reference the refusal naming both (markupsMismatchDialog);
  // either changes nothing and returns false.
  bool openMarkups(const QString& path);
  // Sessions (docs/ui.md, "Sessions and crash recovery"; ui/main_window_session.cpp). Save
  // writes the series' UIDs and source, the document and the views. Open reads the file (a
  // bad one: sessionErrorDialog), opens its series (from `folder` when given, else from where
  // it came) unless it is open, and applies it when the series has opened; a series of
  // another patient or Frame of Reference is refused (sessionMismatchDialog). false: nothing
  // changed.
  bool saveSession(const QString& path, QString* error);
  bool openSession(const QString& path, const QString& folder = QString());
  Autosave* autosave() const { return autosave_; }

  // File > Open Measurement Report: a DICOM SR (ours or another viewer's: SCOORD3D, or 2D
  // SCOORD on this series' images) added to the document as one step. A report of another
  // patient, study or Frame of Reference, or naming images not in the series, is refused
  // (reportRefusedDialog, naming both values); false: nothing changed.
  bool openMeasurementReport(const QString& path);

  // What of the open study's document lies on the open series (its Frame of Reference),
  // bound to its patient and study: what Export Picks and Store Picks write.
  markups::Document markupsOfSeries() const;
  MeasureTool* measureTool() const { return measure_; }
  // Segment mode, the Segments dock and File > Export Segment / Open Segmentation
  // (ui/segment, docs/segment.md). openSegmentation refuses a SEG of another patient, study
  // or Frame of Reference (segmentationMismatchDialog, naming both) and an unreadable one
  // (segmentationErrorDialog); false: nothing changed.
  SegmentTool* segmentTool() const { return segment_; }
  bool openSegmentation(const QString& path);

  const OpenSeries* series() const { return series_.get(); }
  // The open study's document (ui/document): what the reader made in it, and its undo history.
  StudyDocument* document() const { return document_; }
  DocumentLibrary* documents() const { return documents_; }
  DvrView* dvrView() const { return dvr_; }
  MprView* mprView(render::PatientPlane plane) const { return mpr_[static_cast<int>(plane)]; }
  // The picked plane as a 2D pane (P): it and the 3D view side by side, or the 2x2 grid.
  MprView* pickedView() const { return picked_; }
  void setPickedPlaneLayout(bool on);
  bool pickedPlaneLayout() const { return pickedLayout_; }
  // Slab from pick (B): the picked plane's slab spans the last pick's WYSIWYP interval.
  bool slabFromPick(QString* why);
  ObliqueMpr* obliqueMpr() const { return oblique_; }
  SlabPanel* slabPanel() const { return slabPanel_; }
  SeriesBrowser* seriesBrowser() const { return seriesBrowser_; }
  ProfilePlot* profilePlot() const { return profile_; }
  QString pickStatusText() const;
  QString cursorStatusText() const;
  QWidget* maximisedPane() const { return maximised_; }
  void toggleMaximise(QWidget* pane);
  void renderAll();

 signals:
  void seriesOpened();
  void loadFailed(const QString& message, const QString& details);
  void loadCancelled();
  void refused(const QString& message);  // a refusal or error dialog was shown (refuse())

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildPanes();
  void buildActions();
  void buildMenus();
  void buildToolBar();
  void buildDocks();
  void buildStatusBar();
  void connectLoader();
  void connectPanes();

  void chooseAndLoad(const QString& path, const std::vector<io::SeriesInfo>& series);
  void showLoadError(const QString& message, const QString& details);
  void setLoadingUi(bool loading);

  // Re-applies series_->scene to the renderer; interactive: one of a run of edits, drawn at
  // the level of detail until they pause (DvrView::Redraw).
  void sceneChanged(bool interactive = false);
  // The document's rendering, slabs and oblique planes: set up when a series opens (a new
  // study's document starts from what it opens with), applied after every undo or redo, and
  // each change by the reader recorded as one step.
  void openDocumentViews();
  void applyDocumentViews();
  void recordViews(const QString& what);
  std::array<MprView*, 4> slabPanes() const;  // ui::SlabPane order
  void moveCrosshairs(const core::Vec3& lps, MprView* except);
  void onCursorMoved(const core::Vec3& lps, bool inside, std::array<int, 3> ijk, double value);
  // interactive: a pane's drag or keys (the 3D view's slice drawn at the level of detail).
  void applyWindowLevel(double window, double level, MprView* except, bool interactive = false);
  void showIdentity();
  std::optional<Session> currentSession() const;
  void applySession(const Session& session, const QString& stepText);
  void offerRestore();  // a crash's autosave of the study just opened: restore or discard
  // A refusal or error as a dialog (objectName for tests) and in the status bar.
  void refuse(const QString& objectName, const QString& title, const QString& text, const QString& info);  // title bar and every pane's corner annotations for the open study
  void showHelp();
  void showAbout();

  std::shared_ptr<OpenSeries> series_;
  DocumentLibrary* documents_ = nullptr;
  StudyDocument* document_ = nullptr;
  QMetaObject::Connection documentConnection_;
  bool applyingDocument_ = false;
  Autosave* autosave_ = nullptr;
  std::unique_ptr<Session> pendingSession_;  // applied when its series has opened
  QString pendingSeriesUid_;                 // the series a session opens from its folder
  std::set<std::string> restoreOffered_;     // study keys whose autosave was offered this run
  DvrView* dvr_ = nullptr;
  std::array<MprView*, 3> mpr_{};
  std::array<QWidget*, 4> panes_{};
  MprView* picked_ = nullptr;
  QWidget* pickedFrame_ = nullptr;
  QGridLayout* paneGrid_ = nullptr;
  bool pickedLayout_ = false;
  ObliqueMpr* oblique_ = nullptr;
  PickedPlane* pickedPlane_ = nullptr;
  SlabPanel* slabPanel_ = nullptr;
  SeriesBrowser* seriesBrowser_ = nullptr;  // the Series dock
  QAction* pickedLayoutAction_ = nullptr;
  QAction* slabFromPickAction_ = nullptr;
  QWidget* maximised_ = nullptr;
  ProfilePlot* profile_ = nullptr;
  RenderingPanel* rendering_ = nullptr;
  PickMethodChoice* pickChoice_ = nullptr;
  ClickToSlice* clickToSlice_ = nullptr;
  MeasureTool* measure_ = nullptr;
  SegmentTool* segment_ = nullptr;
  TraceTool* trace_ = nullptr;
  CurveEditor* curve_ = nullptr;
  CprView* cpr_ = nullptr;
  CutTools* cuts_ = nullptr;
  CropBoxPanes* cropPanes_ = nullptr;
  RecentFolders* recent_ = nullptr;
  LoadWorker* loader_ = nullptr;
  bool chooseSeriesAutomatically_ = false;

  QAction* openAction_ = nullptr;
  QAction* hideDvrAction_ = nullptr;
  QAction* hidePatientAction_ = nullptr;  // View > Hide Patient Details
  QDialog* help_ = nullptr;               // F1, one window
  QAction* openPacsAction_ = nullptr;  // File > Open from PACS (ui/pacs/pacs_dialog.h)
  PacsStore* pacsStore_ = nullptr;     // File > Store Picks to PACS
  QMenu* viewMenu_ = nullptr;
  QLabel* cursorLabel_ = nullptr;
  QLabel* pickLabel_ = nullptr;
  QLabel* warningsLabel_ = nullptr;  // "N load warnings", all of them in its tooltip
  QProgressBar* progress_ = nullptr;
  std::optional<BusyCursor> loadingCursor_;  // Qt::BusyCursor while the loader works
  QPushButton* cancelButton_ = nullptr;
};

}  // namespace ui
