#include "ui/segment/segment_tool.h"

#include <QAction>
#include <QEvent>
#include <QMouseEvent>
#include <QProgressDialog>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "io/nrrd_writer.h"
#include "io/series.h"
#include "picking/pick.h"
#include "segment/edit.h"
#include "segment/grow.h"
#include "segment/mesh.h"
#include "segment/seg_dicom.h"
#include "ui/document/identity_text.h"
#include "ui/document/study_document.h"
#include "ui/loading/open_series.h"
#include "ui/segment/seg_identity.h"
#include "ui/segment/segment_overlay.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"

namespace ui {
namespace {

constexpr int kClickSlopPx = 4;

// The index box (clipped to the grid) holding every voxel centre within radiusMm of centreLps.
segment::Box sphereBox(const core::Grid& g, const core::Vec3& c, double r) {
  segment::Box b;
  b.lo = {g.dims[0], g.dims[1], g.dims[2]};
  b.hi = {0, 0, 0};
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int n = 0; n < 8; ++n) {
    const core::Vec3 corner{c.x + ((n & 1) ? r : -r), c.y + ((n & 2) ? r : -r), c.z + ((n & 4) ? r : -r)};
    const core::Vec3 ijk = g.lpsToIndex(corner);
    const double v[3] = {ijk.x, ijk.y, ijk.z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], v[a]);
      hi[a] = std::max(hi[a], v[a]);
    }
  }
  for (size_t a = 0; a < 3; ++a) {
    b.lo[a] = std::clamp<int64_t>(int64_t(std::floor(lo[a])) - 1, 0, g.dims[a]);
    b.hi[a] = std::clamp<int64_t>(int64_t(std::ceil(hi[a])) + 2, 0, g.dims[a]);
  }
  return b;
}

segment::Box unite(const segment::Box& a, const segment::Box& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  segment::Box u;
  for (size_t i = 0; i < 3; ++i) {
    u.lo[i] = std::min(a.lo[i], b.lo[i]);
    u.hi[i] = std::max(a.hi[i], b.hi[i]);
  }
  return u;
}

QString errorText(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const segment::Cancelled&) {
    return "cancelled";
  } catch (const std::exception& x) {
    return QString::fromStdString(x.what());
  } catch (...) {
    return "unknown error";
  }
}

// Runs work on runner once the tests' gate opens (a cancel while it waits ends it) and hands
// its result, or the text of what it threw, to finish on context's thread.
template <class Result>
bool startGated(JobRunner& runner, QObject* context, const std::function<bool()>& gate,
                std::function<Result(const std::atomic<bool>*)> work,
                std::function<void(std::shared_ptr<Result>, const QString&)> finish) {
  return runner.start(
      [&runner, context, gate, work = std::move(work), finish]() -> JobRunner::Deliver {
        const std::atomic<bool>* cancel = runner.cancelFlag();
        while (gate && !gate()) {
          if (cancel->load()) throw segment::Cancelled();
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        auto result = std::make_shared<Result>(work(cancel));
        return [context, finish, result] {
          QMetaObject::invokeMethod(context, [finish, result] { finish(result, {}); }, Qt::QueuedConnection);
        };
      },
      [context, finish](std::exception_ptr e) -> JobRunner::Deliver {
        const QString error = errorText(e);
        return [context, finish, error] {
          QMetaObject::invokeMethod(context, [finish, error] { finish(nullptr, error); }, Qt::QueuedConnection);
        };
      });
}

std::array<int64_t, 3> marginFor(const core::Grid& g, double mm) {
  return {int64_t(std::ceil(mm / g.spacingMm.x)) + 2, int64_t(std::ceil(mm / g.spacingMm.y)) + 2,
          int64_t(std::ceil(mm / g.spacingMm.z)) + 2};
}

}  // namespace

SegmentTool::SegmentTool(DvrView* dvr, std::array<MprView*, 4> panes, QWidget* window)
    : QObject(window), dvr_(dvr), panes_(panes) {
  growAction_ = new QAction("&Grow Segment", window);
  growAction_->setObjectName("segmentGrowAction");
  growAction_->setShortcut(Qt::Key_G);
  growAction_->setToolTip("Segment (G): click what you see in the 3D view, or a point in an MPR pane, to grow it "
                          "as a new segment");
  paintAction_ = new QAction("&Paint Segment", window);
  paintAction_->setObjectName("segmentPaintAction");
  paintAction_->setShortcut(Qt::Key_D);
  paintAction_->setToolTip("Brush (D): drag in an MPR pane to paint a ball of the brush radius into the selected segment");
  eraseAction_ = new QAction("&Erase Segment", window);
  eraseAction_->setObjectName("segmentEraseAction");
  eraseAction_->setShortcut(Qt::Key_E);
  eraseAction_->setToolTip("Eraser (E): drag in an MPR pane to erase a ball of the brush radius from the selected segment");
  const std::array<std::pair<QAction*, Mode>, 3> modes{
      {{growAction_, Mode::Grow}, {paintAction_, Mode::Paint}, {eraseAction_, Mode::Erase}}};
  for (const auto& [action, m] : modes) {
    action->setCheckable(true);
    window->addAction(action);
    const Mode mode = m;
    connect(action, &QAction::toggled, this, [this, mode](bool on) {
      if (on) setMode(mode);
      else if (mode_ == mode) setMode(Mode::None);
    });
  }
  for (size_t i = 0; i < panes_.size(); ++i) {
    overlays_[i] = std::make_unique<SegmentSliceOverlay>(panes_[i]);
    panes_[i]->vtkWidget()->installEventFilter(this);
    connect(panes_[i], &MprView::planeChanged, this, [this, i] {
      std::vector<const Segment*> drawn;
      for (int r = 0; r < count(); ++r)
        if (shown(r)) drawn.push_back(&segments_[size_t(r)]);
      overlays_[i]->show(drawn, selected_ >= 0 ? segments_[size_t(selected_)].id : -1);
    });
  }
}

SegmentTool::~SegmentTool() {
  runner_.stop();  // the jobs end (cancelled) before the members they report to go
  deriveRunner_.stop();
}

void SegmentTool::setSeries(std::shared_ptr<const OpenSeries> series) {
  if (series != series_) {
    discardPending("another series was opened");
    derivedByMask_.clear();  // quantities are of the series' values
    deriveFailed_.clear();
    deriveRunner_.cancel();  // finishDerive drops what it had: another series
  }
  series_ = std::move(series);
  strokeMap_.reset();
  derived_.clear();
  announced_.clear();
  emit surfacesChanged();  // none yet on the new series
}

void SegmentTool::setDocument(StudyDocument* document) {
  if (document != document_) {
    discardPending("another study was opened");
    deriveRunner_.cancel();  // finishDerive drops what it had: another document
  }
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) connect(document_, &StudyDocument::changed, this, &SegmentTool::syncFromDocument);
  selected_ = -1;
  syncFromDocument();
}

std::string SegmentTool::frameOfReference() const {
  return series_ ? series_->data.volume->identity.frameOfReferenceUid : std::string();
}

bool SegmentTool::onSeries(int row) const {
  if (!series_ || row < 0 || row >= count()) return false;
  const std::string& f = segments_[size_t(row)].frameOfReferenceUid;
  return f.empty() || f == frameOfReference();
}

bool SegmentTool::editable(int row) const {
  return onSeries(row) && sameGrid(segments_[size_t(row)].mask->grid, series_->data.volume->grid);
}

void SegmentTool::setMode(Mode mode) {
  if (strokeMap_) endStroke();
  mode_ = mode;
  const QSignalBlocker g(growAction_), p(paintAction_), e(eraseAction_);
  growAction_->setChecked(mode == Mode::Grow);
  paintAction_->setChecked(mode == Mode::Paint);
  eraseAction_->setChecked(mode == Mode::Erase);
  if (mode == Mode::Grow) emit message("Segment: click a structure in the 3D view, or a point in an MPR pane (G ends)", 6000);
  if (mode == Mode::Paint) emit message(QString("Paint: drag in an MPR pane, brush %1 mm (D ends)").arg(brushRadiusMm_), 6000);
  if (mode == Mode::Erase) emit message(QString("Erase: drag in an MPR pane, brush %1 mm (E ends)").arg(brushRadiusMm_), 6000);
}

void SegmentTool::select(int row) {
  selected_ = row >= 0 && row < count() ? row : -1;
  redrawPanes();
  scheduleRender();
  emit segmentsChanged();
}

// ---- the document ---------------------------------------------------------------------

void SegmentTool::syncFromDocument() {
  const int selectedId = selected_ >= 0 && selected_ < count() ? segments_[size_t(selected_)].id : -1;
  segments_ = document_ ? document_->state().segments : std::vector<Segment>{};
  selected_ = -1;
  for (int r = 0; r < count(); ++r)
    if (segments_[size_t(r)].id == selectedId) selected_ = r;
  redrawPanes();
  if (!(document_ && document_->inGesture() && strokeMap_)) updateSurfaces();
  scheduleRender();
  emit segmentsChanged();
}

void SegmentTool::commit(const std::vector<Segment>& next, const QString& what) {
  if (!document_) return;
  DocumentState state = document_->state();
  state.segments = next;
  if (document_->inGesture()) document_->updateGesture(state);
  else document_->change(state, what);
}

void SegmentTool::commitMask(int row, std::shared_ptr<const SegmentMask> mask, const QString& what) {
  std::vector<Segment> next = segments_;
  next[size_t(row)].mask = std::move(mask);
  commit(next, what);
}

void SegmentTool::redrawPanes() {
  std::vector<const Segment*> drawn;
  for (int r = 0; r < count(); ++r)
    if (shown(r)) drawn.push_back(&segments_[size_t(r)]);
  const int selectedId = selected_ >= 0 ? segments_[size_t(selected_)].id : -1;
  for (auto& o : overlays_) o->show(drawn, selectedId);
}

void SegmentTool::updateSurfaces() {
  std::map<int, Derived> kept;
  std::vector<std::shared_ptr<const SegmentMask>> missing;
  for (int r = 0; r < count(); ++r) {
    if (!onSeries(r)) continue;
    const Segment& s = segments_[size_t(r)];
    const auto it = derived_.find(s.id);
    if (it != derived_.end() && it->second.mask == s.mask) {
      kept[s.id] = it->second;
    } else if (std::optional<Derived> found = derivedByMask_.find(s.mask)) {  // undo, redo
      found->mask = s.mask;
      kept[s.id] = *found;
    } else if (s.mask->box.empty()) {  // a paint's new segment: nothing to derive
      kept[s.id] = deriveSegment(s.mask, {}, nullptr, false);
    } else {
      // Not made by an edit (a brush stroke, a session, a redo to a state never derived): on
      // the worker. Its previous surface, if any, stays drawn until the new one arrives.
      if (!failed(s.mask)) missing.push_back(s.mask);
      if (it != derived_.end()) kept[s.id] = it->second;
    }
  }
  derived_ = std::move(kept);
  startDerive(std::move(missing));
  std::vector<picking::Surface> now = sceneSurfaces();
  const auto same = [](const picking::Surface& a, const picking::Surface& b) {
    return a.mesh == b.mesh && a.opacity == b.opacity && a.colour == b.colour && a.name == b.name;
  };
  if (std::equal(now.begin(), now.end(), announced_.begin(), announced_.end(), same)) return;
  announced_ = std::move(now);
  emit surfacesChanged();
}

std::vector<picking::Surface> SegmentTool::sceneSurfaces() const {
  std::vector<picking::Surface> out;
  for (int r = 0; r < count(); ++r) {
    if (!shown(r)) continue;
    const Segment& s = segments_[size_t(r)];
    const auto it = derived_.find(s.id);
    if (it == derived_.end() || !it->second.surface) continue;
    picking::Surface surface;
    surface.mesh = it->second.surface;
    surface.opacity = s.opacity;
    surface.colour = {s.colour[0] / 255.0, s.colour[1] / 255.0, s.colour[2] / 255.0};
    surface.name = s.name;
    out.push_back(std::move(surface));
  }
  return out;
}

bool SegmentTool::derivePending(int row) const {
  if (!onSeries(row) || (strokeMap_ && row == strokeRow_)) return false;
  const Segment& s = segments_[size_t(row)];
  const auto it = derived_.find(s.id);
  return (it == derived_.end() || it->second.mask != s.mask) && !failed(s.mask);
}

bool SegmentTool::failed(const std::shared_ptr<const SegmentMask>& mask) const {
  return std::any_of(deriveFailed_.begin(), deriveFailed_.end(),
                     [&mask](const std::weak_ptr<const SegmentMask>& f) { return f.lock() == mask; });
}

void SegmentTool::remember(const Derived& d) {
  if (!d.mask) return;
  Derived kept = d;
  kept.mask = nullptr;  // the cache's weak key: the mask lives no longer than the undo stack holds it
  derivedByMask_.keep(d.mask, kept);
}

const segment::Quantities* SegmentTool::quantitiesAt(int row) const {
  if (row < 0 || row >= count()) return nullptr;
  const auto it = derived_.find(segments_[size_t(row)].id);
  if (it == derived_.end() || it->second.mask != segments_[size_t(row)].mask) return nullptr;
  return &it->second.quantities;
}

int64_t SegmentTool::overlayPixels(int pane) const { return overlays_[size_t(pane)]->filledPixels(); }

// The panes' overlays. The 3D view draws segments only as scene surfaces, which
// surfacesChanged redraws: a frame here would be a second one (0.6 s with a liver's surface).
void SegmentTool::scheduleRender() {
  if (renderPending_) return;
  renderPending_ = true;
  QTimer::singleShot(0, this, [this] {
    renderPending_ = false;
    for (MprView* p : panes_)
      if (p->isVisible()) p->vtkWidget()->renderWindow()->Render();
  });
}

segment::LabelMap SegmentTool::labelMap(int row) const {
  if (row < 0 || row >= count()) return {};
  return labelMapOf(*segments_[size_t(row)].mask);
}

// ---- growing ----------------------------------------------------------------------------

bool SegmentTool::takeDvrClick(const QPointF& logicalPos) {
  if (mode_ != Mode::Grow) return false;
  growAtDvr(logicalPos);
  return true;
}

bool SegmentTool::growAtDvr(const QPointF& logicalPos) {
  picking::Ray ray;
  if (!series_ || !dvr_->rayAt(logicalPos, ray)) return false;
  picking::PickOptions options;
  options.position = picking::Position::Centre;
  const picking::PickResult pick = picking::Picker(series_->scene).pick(ray, options);
  if (!pick.hit) {
    emit message(QString("Segment: %1 - nothing grown").arg(picking::missReasonText(pick.reason)), 6000);
    return false;
  }
  if (pick.kind == picking::PickResult::Kind::Surface) {
    // What is seen there is a surface (a segment's or an opened mesh), not a structure of the volume.
    emit message(QString("Segment: the click shows the surface %1 - hide it or lower its opacity to grow what lies "
                         "behind it; nothing grown").arg(untrustedText(series_->scene.surfaces[size_t(pick.surface)].name)), 8000);
    return false;
  }
  // The scene copied as it is now (the worker must not read the live one, which the GUI thread
  // edits); the series held alive while the job runs.
  Pending p;
  p.what = "Grow Segment";
  return startJob(p, [series = series_, scene = series_->scene, ray, pick](const std::atomic<bool>* cancel) {
    return growFromPickJob(scene, ray, pick, cancel);
  });
}

bool SegmentTool::growAtSeed(const core::Vec3& seedLps) {
  if (!series_) return false;
  if (!segment::insideGrid(series_->data.volume->grid, seedLps)) {
    emit message("Segment: the seed lies outside the volume - nothing grown", 6000);
    return false;
  }
  Pending p;
  p.what = "Grow Segment";  // as growAtDvr: the scene copied, the series held
  return startJob(p, [series = series_, scene = series_->scene, seedLps](const std::atomic<bool>* cancel) {
    return growJob(scene, seedLps, cancel);
  });
}

// ---- the worker -------------------------------------------------------------------------

bool SegmentTool::startJob(Pending pending, std::function<SegmentEdit(const std::atomic<bool>*)> job) {
  if (pending_) {
    emit message(QString("Segment: %1 is still running - wait for it, or press Cancel; nothing started")
                     .arg(pending_->discarded ? "a cancelled edit" : pending_->what),
                 6000);
    return false;
  }
  pending.document = document_;
  pending.series = series_.get();
  const bool started = startGated<SegmentEdit>(
      runner_, this, jobGate_, std::move(job),
      [this](std::shared_ptr<SegmentEdit> result, const QString& error) { finishJob(std::move(result), error); });
  if (!started) return false;
  pending_ = std::move(pending);
  busyCursor_.emplace(Qt::BusyCursor);  // the window answers; the edit is on its way
  if (!progress_) {
    progress_ = new QProgressDialog(dvr_->window());
    progress_->setObjectName("segmentProgress");
    progress_->setWindowTitle("Segment");
    progress_->setRange(0, 0);  // busy: the grow cannot tell how far it is
    progress_->setWindowModality(Qt::NonModal);  // the panes stay usable
    progress_->setAutoReset(false);
    progress_->setAutoClose(false);
    progress_->setMinimumDuration(std::numeric_limits<int>::max());  // shown by progressDelay_ only
    progress_->reset();
    connect(progress_, &QProgressDialog::canceled, this, &SegmentTool::cancelEdit);
    progressDelay_ = new QTimer(this);
    progressDelay_->setSingleShot(true);
    progressDelay_->setInterval(1000);
    connect(progressDelay_, &QTimer::timeout, this, [this] {
      if (pending_ && !pending_->discarded) progress_->show();
    });
  }
  const io::Volume& volume = *series_->data.volume;
  progress_->setLabelText(QString("%1 on series %2...")
                              .arg(pending_->what, untrustedText(volume.description.empty() ? volume.modality : volume.description)));
  progressDelay_->start();
  emit message(pending_->what + ": running (the window stays usable; Cancel in its dialog after a second)", 4000);
  return true;
}

void SegmentTool::cancelEdit() {
  if (!pending_ || pending_->discarded) return;
  discardPending("cancelled");
}

void SegmentTool::discardPending(const QString& why) {
  if (!pending_ || pending_->discarded) return;
  pending_->discarded = true;
  runner_.cancel();
  if (progressDelay_) progressDelay_->stop();
  if (progress_) progress_->hide();
  emit message(QString("%1: %2 - nothing changed").arg(pending_->what, why), 6000);
}

void SegmentTool::finishJob(std::shared_ptr<SegmentEdit> result, const QString& error) {
  if (!pending_) return;
  // Never into a gesture another tool is drawing (it would become part of that step).
  if (!pending_->discarded && document_ && document_->inGesture()) {
    QTimer::singleShot(50, this, [this, result, error] { finishJob(result, error); });
    return;
  }
  const Pending p = *pending_;
  pending_.reset();
  busyCursor_.reset();
  progressDelay_->stop();
  progress_->hide();
  const BusyCursor wait;  // the commit draws the new surface on the GUI thread
  bool committed = false;
  if (p.discarded) {
    // Its message was given when it was discarded.
  } else if (p.document != document_ || p.series != series_.get() || !document_) {
    emit message(p.what + ": the study or series changed meanwhile - discarded", 6000);  // setSeries discards first
  } else if (!result) {
    emit message(QString("Segment: %1 - nothing %2").arg(error, p.segmentId < 0 ? "grown" : "changed"), 6000);
  } else if (p.segmentId < 0) {
    committed = addGrown(*result, p.what);
  } else if (result->changed == 0) {
    emit message(p.what + ": nothing changed", 5000);
  } else {
    int row = -1;
    for (int r = 0; r < count(); ++r)
      if (segments_[size_t(r)].id == p.segmentId) row = r;
    if (row < 0 || segments_[size_t(row)].mask != p.from) {
      emit message(p.what + ": the segment was changed meanwhile - discarded", 6000);
    } else {
      derived_[p.segmentId] = result->derived;  // updateSurfaces keeps it: the same mask
      remember(result->derived);
      commitMask(row, result->derived.mask, p.what);
      emit message(QString("%1: %2 voxels changed").arg(p.what).arg(result->changed), 5000);
      committed = true;
    }
  }
  emit editFinished(committed);
}

// ---- deriving masks no edit made ----------------------------------------------------------

void SegmentTool::startDerive(std::vector<std::shared_ptr<const SegmentMask>> masks) {
  // One at a time: finishDerive starts the next for what is missing then, so the newest state
  // wins. A running derive is not cancelled when its mask is undone: the redo finds it derived.
  if (derive_ || masks.empty() || !series_) return;
  const bool started = startGated<std::vector<Derived>>(
      deriveRunner_, this, jobGate_,
      [series = series_, masks](const std::atomic<bool>* cancel) {
        std::vector<Derived> results;
        const core::VolumeView values = series->data.volume->view();
        for (const auto& mask : masks) {
          if (cancel->load()) throw segment::Cancelled();
          // As an edit's: the surface's BVH and polydata too, so the frame and the first pick build none.
          results.push_back(deriveSegment(mask, labelMapOf(*mask),
                                          sameGrid(mask->grid, series->data.volume->grid) ? &values : nullptr, true,
                                          [cancel] { return cancel->load(); }));
        }
        return results;
      },
      [this](std::shared_ptr<std::vector<Derived>> results, const QString& error) {
        finishDerive(std::move(results), error);
      });
  if (started) derive_ = Derive{document_, series_.get(), std::move(masks)};
}

void SegmentTool::finishDerive(std::shared_ptr<std::vector<Derived>> results, const QString& error) {
  if (!derive_) return;
  const Derive d = std::move(*derive_);
  derive_.reset();
  if (d.document == document_ && d.series == series_.get()) {
    if (results) {
      for (const Derived& r : *results) {
        remember(r);  // a mask undone meanwhile may come back by redo
        for (const Segment& s : segments_)
          if (s.mask == r.mask) derived_[s.id] = r;  // installed only where it is still the current mask
      }
    } else if (error != "cancelled") {
      deriveFailed_.insert(deriveFailed_.end(), d.masks.begin(), d.masks.end());
      emit message("Segment: its surface and quantities could not be computed: " + error, 8000);
    }
  }
  if (strokeMap_) return;  // the stroke's end derives what is then missing
  updateSurfaces();  // announces the surfaces, derives what is still missing
  emit segmentsChanged();
}

bool SegmentTool::addGrown(const SegmentEdit& grown, const QString& how) {
  if (grown.changed == 0) {
    emit message("Segment: nothing grew from there", 6000);
    return false;
  }
  std::vector<Segment> next = segments_;
  Segment s;
  for (const Segment& o : segments_) s.id = std::max(s.id, o.id);
  s.id += 1;
  s.name = "Segment " + std::to_string(s.id);
  s.colour = segmentColour(s.id - 1);
  s.frameOfReferenceUid = frameOfReference();
  s.mask = grown.derived.mask;
  derived_[s.id] = grown.derived;  // its surface and quantities, made by the job
  remember(grown.derived);
  next.push_back(s);
  selected_ = int(next.size()) - 1;
  commit(next, how);
  selected_ = int(segments_.size()) - 1;
  emit segmentsChanged();
  const double ml = grown.changed * segment::voxelVolumeMm3(s.mask->grid) / 1000.0;
  emit message(QString("%1: %2 ml grown in [%3, %4]")
                   .arg(QString::fromStdString(s.name))
                   .arg(ml, 0, 'f', 2)
                   .arg(grown.estimate.range.lo, 0, 'f', 0)
                   .arg(grown.estimate.range.hi, 0, 'f', 0),
               8000);
  return true;
}

// ---- the brush --------------------------------------------------------------------------

void SegmentTool::beginStroke(bool erase) {
  if (!series_ || !document_ || strokeMap_) return;
  int row = editable(selected_) ? selected_ : -1;
  if (row < 0 && erase) {
    emit message("Erase: select a segment on this series first", 5000);
    return;
  }
  document_->beginGesture();
  if (row < 0) {  // paint starts a new, empty segment
    std::vector<Segment> next = segments_;
    Segment s;
    for (const Segment& o : segments_) s.id = std::max(s.id, o.id);
    s.id += 1;
    s.name = "Segment " + std::to_string(s.id);
    s.colour = segmentColour(s.id - 1);
    s.frameOfReferenceUid = frameOfReference();
    auto empty = std::make_shared<SegmentMask>();
    empty->grid = series_->data.volume->grid;
    s.mask = empty;
    next.push_back(s);
    row = int(next.size()) - 1;
    selected_ = row;
    commit(next, "Paint");
    selected_ = row;
  }
  strokeRow_ = row;
  strokeErase_ = erase;
  strokeMap_ = labelMapOf(*segments_[size_t(row)].mask);
  strokeBox_ = segments_[size_t(row)].mask->box;
  strokeLast_.reset();
}

void SegmentTool::strokeTo(const core::Vec3& lps) {
  if (!strokeMap_) return;
  // Balls every half radius along the stroke: a fast drag leaves no gaps.
  std::vector<core::Vec3> centres;
  if (strokeLast_) {
    const core::Vec3 d = lps - *strokeLast_;
    const double length = norm(d);
    const int steps = std::max(1, int(std::ceil(length / std::max(0.1, 0.5 * brushRadiusMm_))));
    for (int s = 1; s <= steps; ++s) centres.push_back(*strokeLast_ + (double(s) / steps) * d);
  } else {
    centres.push_back(lps);
  }
  strokeLast_ = lps;
  int64_t changed = 0;
  segment::Box reach = strokeBox_;
  for (const core::Vec3& c : centres) {
    changed += strokeErase_ ? segment::eraseSphere(*strokeMap_, c, brushRadiusMm_, 1)
                            : segment::paintSphere(*strokeMap_, c, brushRadiusMm_, 1);
    if (!strokeErase_) reach = unite(reach, sphereBox(strokeMap_->grid, c, brushRadiusMm_));
  }
  if (changed == 0) return;
  strokeBox_ = reach;
  commitMask(strokeRow_, maskOf(*strokeMap_, 1, strokeBox_), strokeErase_ ? "Erase" : "Paint");
}

void SegmentTool::endStroke() {
  if (!strokeMap_) return;
  strokeMap_.reset();
  strokeLast_.reset();
  document_->endGesture(strokeErase_ ? "Erase" : "Paint");
  syncFromDocument();  // the surface and quantities, skipped while drawing
}

// ---- edits of the selected segment ------------------------------------------------------

bool SegmentTool::editSelected(const QString& what, const MaskEdit& edit) {
  if (!editable(selected_)) {
    emit message(what + ": select a segment on this series first", 5000);
    return false;
  }
  Pending p;
  p.what = what;
  p.segmentId = segments_[size_t(selected_)].id;
  p.from = segments_[size_t(selected_)].mask;
  return startJob(p, [series = series_, mask = p.from, edit](const std::atomic<bool>* cancel) {
    return editJob(*mask, edit, series->data.volume->view(), cancel);
  });
}

bool SegmentTool::growBy(double mm) {
  if (mm == 0) return false;
  return editSelected(mm > 0 ? "Grow" : "Shrink", [mm](segment::LabelMap& map, segment::Box& within) {
    if (mm > 0) within = segment::grownBox(within, marginFor(map.grid, mm), map.grid.dims);
    return mm > 0 ? segment::dilate(map, 1, mm) : segment::erode(map, 1, -mm);
  });
}

bool SegmentTool::smooth(double sigmaMm) {
  if (!(sigmaMm > 0)) return false;
  return editSelected("Smooth", [sigmaMm](segment::LabelMap& map, segment::Box& within) {
    within = segment::grownBox(within, marginFor(map.grid, 3 * sigmaMm), map.grid.dims);
    return segment::smooth(map, 1, sigmaMm);
  });
}

bool SegmentTool::keepLargestIsland() {
  return editSelected("Keep Largest Island",
                      [](segment::LabelMap& map, segment::Box&) { return segment::keepLargestIsland(map, 1); });
}

void SegmentTool::rename(int row, const QString& name) {
  if (row < 0 || row >= count() || name.trimmed().isEmpty()) return;
  std::vector<Segment> next = segments_;
  next[size_t(row)].name = name.trimmed().toStdString();
  commit(next, "Rename Segment");
}

void SegmentTool::recolour(int row, const std::array<uint8_t, 3>& colour) {
  if (row < 0 || row >= count()) return;
  std::vector<Segment> next = segments_;
  next[size_t(row)].colour = colour;
  commit(next, "Recolour Segment");
}

void SegmentTool::setLook(int row, double opacity, bool visible) {
  if (row < 0 || row >= count()) return;
  std::vector<Segment> next = segments_;
  Segment& s = next[size_t(row)];
  if (s.opacity == std::clamp(opacity, 0.0, 1.0) && s.visible == visible) return;
  const bool shownChanged = s.visible != visible;
  s.opacity = std::clamp(opacity, 0.0, 1.0);
  s.visible = visible;
  commit(next, shownChanged ? (visible ? "Show Segment" : "Hide Segment") : "Segment Opacity");
}

void SegmentTool::remove(int row) {
  if (row < 0 || row >= count()) return;
  std::vector<Segment> next = segments_;
  next.erase(next.begin() + row);
  if (selected_ == row) selected_ = -1;
  commit(next, "Delete Segment");
}

// ---- files ------------------------------------------------------------------------------

bool SegmentTool::exportSegment(int row, const QString& path, QString* error) const {
  const auto fail = [error](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!series_ || row < 0 || row >= count()) return fail("no segment to export: grow one first (G)");
  if (!editable(row)) return fail("the segment is not on this series' grid");
  // Every export is made from the mask as it is now: the label map, or the surface the 3D view
  // draws when it is derived from this very mask (else meshed here, as its derive would), so a
  // derive still on the worker can make no file stale or leave it without a value.
  const Segment& s = segments_[size_t(row)];
  const auto derived = derived_.find(s.id);
  if (path.endsWith(".stl", Qt::CaseInsensitive) && derived != derived_.end() && derived->second.mask == s.mask &&
      derived->second.surface) {
    segment::Mesh mesh;
    mesh.verticesLps = derived->second.surface->verticesLps;
    mesh.triangles.assign(derived->second.surface->triangles.begin(), derived->second.surface->triangles.end());
    try {
      segment::writeStl(path.toStdString(), mesh, s.name);
    } catch (const std::exception& e) {
      return fail(QString::fromStdString(e.what()));
    }
    return true;
  }
  const segment::LabelMap map = labelMapOf(*s.mask);
  try {
    if (path.endsWith(".nrrd", Qt::CaseInsensitive)) {
      io::NrrdImage image;
      const core::Grid& g = map.grid;
      for (size_t a = 0; a < 3; ++a) image.sizes[a] = int(g.dims[a]);
      image.originLps = {g.originLps.x, g.originLps.y, g.originLps.z};
      for (int a = 0; a < 3; ++a) {
        const core::Vec3 axis = g.spacingMm[a] * core::column(g.direction, a);
        image.axesLps[size_t(a)] = {axis.x, axis.y, axis.z};
      }
      image.labels.assign(map.voxels.begin(), map.voxels.end());
      image.comments.push_back("Sightline segment label map on series " + series_->data.volume->seriesUid);
      const QString colour = QString("%1 %2 %3").arg(s.colour[0] / 255.0).arg(s.colour[1] / 255.0).arg(s.colour[2] / 255.0);
      image.keyValues = {{"Segment0_ID", "Segment_1"},
                         {"Segment0_Name", s.name},
                         {"Segment0_LabelValue", "1"},
                         {"Segment0_Layer", "0"},
                         {"Segment0_Color", colour.toStdString()}};
      io::writeNrrd(path.toStdString(), image);
    } else if (path.endsWith(".stl", Qt::CaseInsensitive)) {
      segment::writeStl(path.toStdString(), segment::labelSurface(map, 1, 0.5, &s.mask->box), s.name);
    } else if (path.endsWith(".dcm", Qt::CaseInsensitive)) {
      if (series_->data.volume->sourceFile.empty()) return fail("the series is not a DICOM series; a DICOM SEG needs one");
      std::vector<std::string> files;
      for (const io::SeriesInfo& info : io::scanFolder(series_->label.toStdString()))
        if (info.uid == series_->data.volume->seriesUid) files = info.files;
      if (files.empty()) return fail("the series' DICOM files are no longer in " + series_->label);
      segment::writeSegmentation(path.toStdString(), map, {{1, s.name}}, files);
    } else {
      return fail("export as .nrrd (label map), .stl (surface) or .dcm (DICOM SEG)");
    }
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  return true;
}

bool SegmentTool::openSegmentation(const QString& path, QString* error, QString* mismatch) {
  if (!series_ || !document_) {
    if (error) *error = "open a study before its segmentation";
    return false;
  }
  SegHeader header;
  try {
    header = readSegHeader(path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = untrustedText(e.what());
    return false;
  }
  const io::StudyIdentity& id = series_->data.volume->identity;
  if (header.identity.patientId != id.patientId) {
    if (mismatch)
      *mismatch = QString("This segmentation was made on %1; the open study is %2.")
                      .arg(patientNamed(header.identity.patientName, header.identity.patientId),
                           patientNamed(id.patientName, id.patientId));
    return false;
  }
  if (header.identity.studyUid != id.studyUid) {
    if (mismatch)
      *mismatch = QString("This segmentation is of study %1; the open study is %2.")
                      .arg(untrustedText(header.identity.studyUid), untrustedText(id.studyUid));
    return false;
  }
  if (header.identity.frameOfReferenceUid != id.frameOfReferenceUid) {
    if (mismatch)
      *mismatch = QString("This segmentation is in Frame of Reference %1; the open series is in %2.")
                      .arg(untrustedText(header.identity.frameOfReferenceUid),
                           id.frameOfReferenceUid.empty() ? QString("none") : untrustedText(id.frameOfReferenceUid));
    return false;
  }
  segment::LabelMap map;
  try {
    map = segment::readSegmentation(path.toStdString(), series_->data.volume->grid);
  } catch (const std::exception& e) {
    if (error) *error = untrustedText(e.what());
    return false;
  }
  std::vector<Segment> next = segments_;
  int nextId = 0;
  for (const Segment& o : segments_) nextId = std::max(nextId, o.id);
  const segment::Box all{{0, 0, 0}, map.grid.dims};
  int added = 0, already = 0;
  for (const auto& [number, name] : header.segments) {
    if (number < 1 || number > 255) continue;
    std::shared_ptr<const SegmentMask> mask = maskOf(map, uint8_t(number), all);
    if (mask->box.empty()) continue;
    // The same voxels already a segment of the study (the SEG opened or retrieved again): once.
    if (std::any_of(segments_.begin(), segments_.end(), [&](const Segment& o) {
          return o.mask && o.frameOfReferenceUid == id.frameOfReferenceUid && o.mask->box.lo == mask->box.lo &&
                 o.mask->box.hi == mask->box.hi && o.mask->inside == mask->inside;
        })) {
      ++already;
      continue;
    }
    Segment s;
    s.id = ++nextId;
    s.name = name.empty() ? "Segment " + std::to_string(s.id) : name;
    s.colour = segmentColour(s.id - 1);
    s.frameOfReferenceUid = id.frameOfReferenceUid;
    s.mask = std::move(mask);
    next.push_back(std::move(s));
    ++added;
  }
  if (added == 0 && already > 0) {
    emit message(QString("%1: its %2 segment(s) are already in the study").arg(path).arg(already), 6000);
    return true;
  }
  if (added == 0) {
    if (error) *error = "the segmentation holds no voxel on this series";
    return false;
  }
  selected_ = int(next.size()) - 1;
  commit(next, "Open Segmentation");
  emit message(QString("Opened %1: %2 segment(s)").arg(path).arg(added), 6000);
  return true;
}

// ---- mouse in the MPR panes -------------------------------------------------------------

bool SegmentTool::eventFilter(QObject* watched, QEvent* event) {
  if (mode_ == Mode::None || !series_) return false;
  int pane = -1;
  for (size_t i = 0; i < panes_.size(); ++i)
    if (watched == panes_[i]->vtkWidget()) pane = int(i);
  if (pane < 0) return false;
  MprView* view = panes_[size_t(pane)];
  const auto type = event->type();
  if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove && type != QEvent::MouseButtonRelease) return false;
  auto* mouse = static_cast<QMouseEvent*>(event);
  if (type == QEvent::MouseButtonPress) {
    if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier) return false;
    pressed_[size_t(pane)] = true;
    pressPos_[size_t(pane)] = mouse->pos();
    if (mode_ != Mode::Grow) {
      beginStroke(mode_ == Mode::Erase);
      strokeTo(view->widgetToLps(mouse->pos()));
    }
    return true;
  }
  if (!pressed_[size_t(pane)]) return false;
  if (type == QEvent::MouseMove) {
    if (mode_ != Mode::Grow) strokeTo(view->widgetToLps(mouse->pos()));
    return true;
  }
  if (mouse->button() != Qt::LeftButton) return true;
  pressed_[size_t(pane)] = false;
  if (mode_ == Mode::Grow) {
    if ((mouse->pos() - pressPos_[size_t(pane)]).manhattanLength() <= kClickSlopPx)
      growAtSeed(view->widgetToLps(mouse->pos()));
  } else {
    strokeTo(view->widgetToLps(mouse->pos()));
    endStroke();
  }
  return true;
}

}  // namespace ui
