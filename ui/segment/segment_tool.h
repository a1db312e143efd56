// Segment mode (docs/segment.md, "In the workstation"; docs/ui.md, "Segments"). Grow (G): a
// left click in the 3D view grows the structure the WYSIWYP pick at the click landed on
// (segment::growFromPick: seeded at the picked interval's centre, in the range of its
// plateau), a click in an MPR pane grows from that point of the slice (segment::grow); each
// grow makes a new segment. Paint (D) / Erase (E): a left drag in an MPR pane paints or
// erases a ball of the brush radius (LPS mm) along the stroke into the selected segment (one
// drag, one step). Grow/shrink by mm, smoothing, keep the largest island, rename, recolour
// and delete act on the selected segment. A grow and the edits of the selected segment run on
// a worker thread (ui/segment/segment_job) with their surface and quantities, under the busy
// cursor, with a progress dialog and Cancel after a second; the window stays live meanwhile.
// Their result is committed when it arrives, only to the document and series it was started on
// (another series or study opened meanwhile discards it, as does Cancel) and only if the edited
// segment is still as it was; one such edit at a time (a second is refused with a message).
// Every edit is one undoable step of the study's
// document (ui/document): each segment's mask is immutable and shared between the steps'
// snapshots, an edit makes a new one (copy-on-write). What is derived from a mask (surface,
// quantities) is kept while the mask lives, so undo and redo find it again; a mask derived by
// no edit (a brush stroke's end, a session, a redo to a state never derived) is derived on a
// second worker with the same job machinery, without blocking the edits, and installed only
// if it is still its segment's mask on the same document and series. Segments are drawn on a series in
// their Frame of Reference only: their cut in every MPR pane (the picked plane's too) and
// their surface in the 3D view, which is a surface of the one scene (sceneSurfaces: drawn
// and picked alike, at the segment's opacity); their quantities (segment::measure) follow
// each edit.
#pragma once
#include <QObject>
#include <QPoint>
#include <QPointF>
#include <QString>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/weak_keyed_cache.h"
#include "picking/surface.h"
#include "segment/grow.h"
#include "ui/busy_cursor.h"
#include "ui/loading/job_runner.h"
#include "ui/segment/segment_job.h"
#include "segment/label_map.h"
#include "segment/measure.h"
#include "ui/segment/segment_state.h"

class QAction;
class QProgressDialog;
class QTimer;
class QWidget;

namespace ui {

class DvrView;
class MprView;
class SegmentSliceOverlay;
class StudyDocument;
struct OpenSeries;

class SegmentTool : public QObject {
  Q_OBJECT
 public:
  enum class Mode { None, Grow, Paint, Erase };

  // panes: the axial, coronal, sagittal and picked-plane panes. window: the actions' shortcuts.
  SegmentTool(DvrView* dvr, std::array<MprView*, 4> panes, QWidget* window);
  ~SegmentTool() override;

  void setSeries(std::shared_ptr<const OpenSeries> series);
  void setDocument(StudyDocument* document);

  QAction* growAction() const { return growAction_; }    // G
  QAction* paintAction() const { return paintAction_; }  // D
  QAction* eraseAction() const { return eraseAction_; }  // E
  Mode mode() const { return mode_; }
  void setMode(Mode mode);
  double brushRadiusMm() const { return brushRadiusMm_; }
  void setBrushRadiusMm(double mm) { brushRadiusMm_ = mm; }

  // Grow: a new segment from the pick at a 3D-view click (WYSIWYP centre) or from a seed
  // (LPS mm). true: the grow runs (its result arrives later, see busy()); false, saying why in
  // message(): nothing visible, a seed outside the volume, another edit still running, ...
  bool takeDvrClick(const QPointF& logicalPos);  // false: not in grow mode (click-to-slice)
  bool growAtDvr(const QPointF& logicalPos);
  bool growAtSeed(const core::Vec3& seedLps);
  // A grow or an edit of the selected segment is running on the worker (or its result is on
  // its way to the GUI thread); editFinished follows when it is over, committed or not.
  bool busy() const { return pending_.has_value(); }
  void cancelEdit();  // the running edit's result is discarded; the document stays as it is
  // The surface and quantities of a mask no edit made are being derived on the worker
  // (deriving(): any; derivePending(row): that segment's current mask). Meanwhile its previous
  // surface stays drawn (none before the first) and quantitiesAt(row) is null.
  bool deriving() const { return derive_.has_value(); }
  bool derivePending(int row) const;
  // Tests: each job (an edit's or a derive's) waits at its start until `open` returns true
  // (polled; Cancel still works), so that what happens while one runs can be driven deterministically.
  void setJobGate(std::function<bool()> open) { jobGate_ = std::move(open); }

  // The brush along a stroke: begin, each point, end (one step). Paints into the selected
  // segment (a new one when none is selected), erases from it.
  void beginStroke(bool erase);
  void strokeTo(const core::Vec3& lps);
  void endStroke();

  // Edits of the selected segment, on the worker as a grow is (true: it runs); false when none
  // is selected (or it is not on this series) or another edit is running.
  bool growBy(double mm);  // < 0: shrink
  bool smooth(double sigmaMm);
  bool keepLargestIsland();
  void rename(int row, const QString& name);
  void recolour(int row, const std::array<uint8_t, 3>& colour);
  // Its surface's opacity in the 3D view and the pick, and whether it is shown at all: one step.
  void setLook(int row, double opacity, bool visible);
  void remove(int row);

  // Rows of the dock: the document's segments in order.
  int count() const { return int(segments_.size()); }
  const Segment& segmentAt(int row) const { return segments_[size_t(row)]; }
  bool onSeries(int row) const;  // its Frame of Reference is the series' (drawn, editable)
  // Its quantities (volume, surface, values, diameter), as of its current mask; null while a
  // stroke is being drawn, while they are derived (derivePending) or when it is not on this series.
  const segment::Quantities* quantitiesAt(int row) const;
  int selected() const { return selected_; }
  void select(int row);
  // The segment's voxels on the series' grid (label 1), for exports and tests.
  segment::LabelMap labelMap(int row) const;

  // File > Export Segment: by extension, .nrrd (label map on the series' grid), .stl (the
  // closed surface in LPS), .dcm (DICOM SEG referencing the series' files).
  bool exportSegment(int row, const QString& path, QString* error) const;
  // File > Open Segmentation: each segment of a DICOM SEG becomes a segment, one step.
  // mismatch: set (and nothing added) when the SEG is of another patient, study or Frame of
  // Reference, naming both; error: a file that cannot be read.
  bool openSegmentation(const QString& path, QString* error, QString* mismatch);

  // Pixels the pane's overlay fills (tests), and the segment surfaces in the 3D view.
  int64_t overlayPixels(int pane) const;
  int surfacesShown() const { return int(sceneSurfaces().size()); }

  // The surfaces of the shown segments on this series (closed meshes in LPS, the segment's
  // colour and opacity), for the scene the renderer and the picker read (ui/cuts/cut_tools
  // puts them there), and the series they belong to.
  std::vector<picking::Surface> sceneSurfaces() const;
  const OpenSeries* series() const { return series_.get(); }

 signals:
  void segmentsChanged();
  void surfacesChanged();  // sceneSurfaces() differs from what it was
  void message(const QString& text, int timeoutMs);
  void editFinished(bool committed);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // The edit on the worker: what it was started on, to check before its result is committed.
  struct Pending {
    QString what;
    StudyDocument* document = nullptr;
    const OpenSeries* series = nullptr;  // held alive by the job
    int segmentId = -1;                  // the edited segment; -1: a grow (a new segment)
    std::shared_ptr<const SegmentMask> from;  // its mask when the edit started
    bool discarded = false;                   // cancelled, or the series or study changed
  };
  using Derived = SegmentDerived;
  // The derive on its worker: the masks it derives and what they were taken from.
  struct Derive {
    StudyDocument* document = nullptr;
    const OpenSeries* series = nullptr;  // held alive by the job
    std::vector<std::shared_ptr<const SegmentMask>> masks;
  };
  // Starts job on the worker (false, saying why, while another runs).
  bool startJob(Pending pending, std::function<SegmentEdit(const std::atomic<bool>*)> job);
  void finishJob(std::shared_ptr<SegmentEdit> result, const QString& error);
  // Derives masks on the derive worker (nothing while one runs: finishDerive starts the next
  // for what is then missing).
  void startDerive(std::vector<std::shared_ptr<const SegmentMask>> masks);
  void finishDerive(std::shared_ptr<std::vector<Derived>> results, const QString& error);
  void remember(const Derived& d);  // kept for its mask while the mask lives
  bool failed(const std::shared_ptr<const SegmentMask>& mask) const;
  void discardPending(const QString& why);
  void syncFromDocument();
  void redrawPanes();
  void updateSurfaces();
  bool shown(int row) const { return onSeries(row) && segments_[size_t(row)].visible; }
  void scheduleRender();
  bool addGrown(const SegmentEdit& grown, const QString& how);
  // Replaces the selected segment's mask (a step, or the stroke's live update).
  void commitMask(int row, std::shared_ptr<const SegmentMask> mask, const QString& what);
  void commit(const std::vector<Segment>& next, const QString& what);
  bool editSelected(const QString& what, const MaskEdit& edit);
  std::string frameOfReference() const;
  bool editable(int row) const;  // on the series and on its grid

  DvrView* dvr_;
  std::array<MprView*, 4> panes_;
  std::shared_ptr<const OpenSeries> series_;
  StudyDocument* document_ = nullptr;
  QAction* growAction_;
  QAction* paintAction_;
  QAction* eraseAction_;
  Mode mode_ = Mode::None;
  double brushRadiusMm_ = 5;
  std::vector<Segment> segments_;
  int selected_ = -1;
  std::map<int, Derived> derived_;  // by segment id: of its current mask, or its last derived one while derivePending
  // The derived data of masks the undo stack still holds (Derived::mask null: the key is weak),
  // beside the current ones in derived_. Four: a liver's surface with its BVH and polydata is
  // some 450 MB; undo and redo of the last steps are instant, older ones derive on the worker.
  core::WeakKeyedCache<SegmentMask, std::optional<Derived>> derivedByMask_{4};
  std::vector<std::weak_ptr<const SegmentMask>> deriveFailed_;  // not retried
  std::vector<picking::Surface> announced_;  // sceneSurfaces() at the last surfacesChanged
  std::array<std::unique_ptr<SegmentSliceOverlay>, 4> overlays_;
  // The stroke being drawn.
  std::optional<segment::LabelMap> strokeMap_;
  segment::Box strokeBox_;
  int strokeRow_ = -1;
  bool strokeErase_ = false;
  std::optional<core::Vec3> strokeLast_;
  std::array<bool, 4> pressed_{};
  std::array<QPoint, 4> pressPos_{};
  bool renderPending_ = false;
  // The worker (declared last: its destructor waits for the job before the members go).
  std::optional<Pending> pending_;
  std::function<bool()> jobGate_;
  std::optional<BusyCursor> busyCursor_;
  QProgressDialog* progress_ = nullptr;
  QTimer* progressDelay_ = nullptr;  // the dialog shows after a second
  JobRunner runner_;
  std::optional<Derive> derive_;
  JobRunner deriveRunner_;  // its own thread: an undo's derive never holds up the next edit
};

}  // namespace ui
