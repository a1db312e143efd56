#include "ui/measure/measure_tool.h"

#include <QAction>
#include <QEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cmath>

#include "render/measure_overlay.h"
#include "ui/document/study_document.h"
#include "ui/loading/open_series.h"
#include "ui/measure/measure_editing.h"
#include "ui/pick/pick_method_choice.h"
#include "ui/views/dvr_view.h"
#include "ui/views/mpr_view.h"

namespace ui {
namespace {

constexpr int kClickSlopPx = 4;  // as the panes' own click detection
constexpr double kLiveDvrSeconds = 0.05;  // a 3D frame this fast keeps up with a drag

std::string labelOf(const std::string& name, const QString& value) { return name + "  " + value.toStdString(); }

QString mmText(double mm) { return QString("%1 mm").arg(mm, 0, 'f', 1); }
QString degText(double deg) { return QString("%1\u00b0").arg(deg, 0, 'f', 1); }

}  // namespace

MeasureTool::MeasureTool(DvrView* dvr, std::array<MprView*, 3> mpr, const PickMethodChoice* choice, QWidget* window)
    : QObject(window), dvr_(dvr), mpr_(mpr), choice_(choice) {
  rulerAction_ = new QAction("&Ruler", window);
  rulerAction_->setObjectName("rulerAction");
  rulerAction_->setShortcut(Qt::Key_M);
  rulerAction_->setToolTip("Ruler (M): click two points in any pane; in the 3D view each is a pick");
  angleAction_ = new QAction("&Angle", window);
  angleAction_->setObjectName("angleAction");
  angleAction_->setShortcut(Qt::Key_A);
  angleAction_->setToolTip("Angle (A): click three points, the second is the vertex");
  for (QAction* a : {rulerAction_, angleAction_}) {
    a->setCheckable(true);
    window->addAction(a);
  }
  connect(rulerAction_, &QAction::toggled, this, [this](bool on) {
    if (on) setKind(Kind::Ruler);
    else if (kind_ == Kind::Ruler) setKind(Kind::None);
  });
  connect(angleAction_, &QAction::toggled, this, [this](bool on) {
    if (on) setKind(Kind::Angle);
    else if (kind_ == Kind::Angle) setKind(Kind::None);
  });
  centreAction_ = new QAction("Measure at Pick &Centre", window);
  centreAction_->setCheckable(true);
  centreAction_->setToolTip("3D view: endpoints at the centre of the picked structure instead of its front surface");

  dvrOverlay_ = std::make_unique<render::MeasureOverlay>(dvr_->renderer());
  for (int i = 0; i < 3; ++i) {
    mprOverlays_[size_t(i)] = std::make_unique<render::MeasureOverlay>(mpr_[size_t(i)]->renderer());
    mpr_[size_t(i)]->vtkWidget()->installEventFilter(this);
    connect(mpr_[size_t(i)], &MprView::planeChanged, this, [this, i] { updatePane(i); });
  }
  dvr_->vtkWidget()->installEventFilter(this);
  editing_ = new MeasureEditing(this, dvr_, mpr_);  // its filters after ours: a grab comes before a placement
}

MeasureTool::~MeasureTool() = default;

void MeasureTool::setSeries(std::shared_ptr<const OpenSeries> series) {
  series_ = std::move(series);
  pending_.clear();
  redraw();
}

void MeasureTool::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) connect(document_, &StudyDocument::changed, this, &MeasureTool::syncFromDocument);
  selected_ = -1;
  forceRedraw_ = true;  // another document: its dock and overlays, even if they look alike
  syncFromDocument();
}

void MeasureTool::syncFromDocument() {
  DocumentState now;
  if (document_) {
    const DocumentState& s = document_->state();
    now.lines = s.lines;
    now.angles = s.angles;
    now.otherCurves = s.otherCurves;
  }
  DocumentState shown;
  shown.lines = measurements_.lines;
  shown.angles = measurements_.angles;
  shown.otherCurves = measurements_.curves;
  // Most steps of the document are not the measurements': no redraw for them.
  if (now == shown && !forceRedraw_) return;
  forceRedraw_ = false;
  measurements_ = {};
  measurements_.lines = std::move(now.lines);
  measurements_.angles = std::move(now.angles);
  measurements_.curves = std::move(now.otherCurves);
  if (selected_ >= count()) selected_ = -1;
  redraw();
  emit measurementsChanged();
}

std::string MeasureTool::frameOfReference() const {
  return series_ ? series_->data.volume->identity.frameOfReferenceUid : std::string();
}

bool MeasureTool::onSeries(int row) const {
  if (row < 0 || row >= count()) return false;
  const size_t lines = measurements_.lines.size();
  const std::string& placedIn = size_t(row) < lines ? measurements_.lines[size_t(row)].frameOfReferenceUid
                                                    : measurements_.angles[size_t(row) - lines].frameOfReferenceUid;
  return placedIn.empty() || placedIn == frameOfReference();
}

void MeasureTool::commit(const markups::Document& next, const QString& what) {
  if (!document_) return;
  DocumentState state = document_->state();
  state.lines = next.lines;
  state.angles = next.angles;
  state.otherCurves = next.curves;
  if (document_->inGesture()) document_->updateGesture(state);
  else document_->change(state, what);
}

void MeasureTool::setKind(Kind kind) {
  kind_ = kind;
  pending_.clear();
  const QSignalBlocker r(rulerAction_), a(angleAction_);
  rulerAction_->setChecked(kind == Kind::Ruler);
  angleAction_->setChecked(kind == Kind::Angle);
  if (kind == Kind::Ruler) emit message("Ruler: click two points (Escape cancels, M ends)", 5000);
  if (kind == Kind::Angle) emit message("Angle: click three points, the second is the vertex (Escape cancels, A ends)", 5000);
  redraw();
}

picking::Position MeasureTool::pickPosition() const {
  return centreAction_->isChecked() ? picking::Position::Centre : picking::Position::Front;
}

bool MeasureTool::takeDvrClick(const QPointF& logicalPos) {
  if (editing_->repickAt(logicalPos)) return true;
  if (!active()) return false;
  placeAtDvr(logicalPos);
  return true;
}

std::optional<core::Vec3> MeasureTool::pickAtDvr(const QPointF& logicalPos) {
  picking::Ray ray;
  if (!series_ || !dvr_->rayAt(logicalPos, ray)) return std::nullopt;
  picking::PickOptions options;
  options.method = choice_->method();
  options.position = pickPosition();
  const picking::PickResult r = picking::pick(series_->scene, ray, options);
  if (!r.hit) {
    emit message(QString("Measure: %1 - no point placed or moved").arg(picking::missReasonText(r.reason)), 5000);
    return std::nullopt;
  }
  return r.positionLps;
}

bool MeasureTool::placeAtDvr(const QPointF& logicalPos) {
  const std::optional<core::Vec3> p = pickAtDvr(logicalPos);
  if (p) placePoint(*p);
  return p.has_value();
}

void MeasureTool::placeAtMpr(MprView* pane, const QPoint& widgetPos) {
  if (pane->hasVolume()) placePoint(pane->widgetToLps(widgetPos));
}

void MeasureTool::placePoint(const core::Vec3& lps) {
  if (!active()) return;
  pending_.push_back(lps);
  const size_t needed = kind_ == Kind::Ruler ? 2 : 3;
  if (pending_.size() >= needed) finishMeasurement();
  else redraw();
}

void MeasureTool::finishMeasurement() {
  markups::Document next = measurements_;
  QString text;
  if (kind_ == Kind::Ruler) {
    next.lines.push_back({nextName('L').toStdString(), {pending_[0], pending_[1]}, frameOfReference()});
    text = QString("%1: %2").arg(QString::fromStdString(next.lines.back().name), mmText(next.lines.back().lengthMm()));
  } else {
    next.angles.push_back({nextName('A').toStdString(), {pending_[0], pending_[1], pending_[2]}, frameOfReference()});
    text = QString("%1: %2").arg(QString::fromStdString(next.angles.back().name), degText(next.angles.back().angleDeg()));
  }
  pending_.clear();
  commit(next, kind_ == Kind::Ruler ? "Place Ruler" : "Place Angle");
  emit message(text, 8000);
}

QString MeasureTool::nextName(char prefix) const {
  const auto taken = [this](const std::string& name) {
    for (const markups::Line& l : measurements_.lines)
      if (l.name == name) return true;
    for (const markups::Angle& a : measurements_.angles)
      if (a.name == name) return true;
    return false;
  };
  size_t n = (prefix == 'L' ? measurements_.lines.size() : measurements_.angles.size()) + 1;
  while (taken(std::string(1, prefix) + "-" + std::to_string(n))) ++n;
  return QString("%1-%2").arg(prefix).arg(n);
}

int MeasureTool::count() const { return int(measurements_.lines.size() + measurements_.angles.size()); }

QString MeasureTool::nameAt(int row) const {
  const size_t lines = measurements_.lines.size();
  return QString::fromStdString(size_t(row) < lines ? measurements_.lines[size_t(row)].name
                                                    : measurements_.angles[size_t(row) - lines].name);
}

QString MeasureTool::valueTextAt(int row) const {
  const size_t lines = measurements_.lines.size();
  return size_t(row) < lines ? mmText(measurements_.lines[size_t(row)].lengthMm())
                             : degText(measurements_.angles[size_t(row) - lines].angleDeg());
}

core::Vec3 MeasureTool::focusPointAt(int row) const {
  const size_t lines = measurements_.lines.size();
  if (size_t(row) < lines) {
    const auto& p = measurements_.lines[size_t(row)].pointsLps;
    return 0.5 * (p[0] + p[1]);
  }
  return measurements_.angles[size_t(row) - lines].pointsLps[1];
}

void MeasureTool::remove(int row) {
  if (row < 0 || row >= count()) return;
  markups::Document next = measurements_;
  const size_t lines = next.lines.size();
  const QString name = nameAt(row);
  if (size_t(row) < lines) next.lines.erase(next.lines.begin() + row);
  else next.angles.erase(next.angles.begin() + (row - int(lines)));
  selected_ = -1;
  commit(next, "Delete " + name);
}

void MeasureTool::clear() {
  pending_.clear();
  selected_ = -1;
  markups::Document next = measurements_;
  next.lines.clear();
  next.angles.clear();
  next.curves.clear();
  commit(next, "Clear Measurements");
  redraw();
}

void MeasureTool::select(int row) {
  selected_ = row >= 0 && row < count() ? row : -1;
  redraw();
  if (selected_ >= 0 && onSeries(selected_)) emit focusRequested(focusPointAt(selected_));
}

// ---- editing (ui/measure/measure_editing drives these) -------------------------------------------

std::vector<core::Vec3> MeasureTool::pointsAt(int row) const {
  if (row < 0 || row >= count()) return {};
  const size_t lines = measurements_.lines.size();
  if (size_t(row) < lines) {
    const auto& p = measurements_.lines[size_t(row)].pointsLps;
    return {p.begin(), p.end()};
  }
  const auto& p = measurements_.angles[size_t(row) - lines].pointsLps;
  return {p.begin(), p.end()};
}

void MeasureTool::movePoint(int row, int index, const core::Vec3& lps) {
  if (index < 0 || size_t(index) >= pointsAt(row).size()) return;
  markups::Document next = measurements_;
  const size_t lines = next.lines.size();
  core::Vec3& point = size_t(row) < lines ? next.lines[size_t(row)].pointsLps[size_t(index)]
                                          : next.angles[size_t(row) - lines].pointsLps[size_t(index)];
  point = lps;
  commit(next, "Move Point of " + nameAt(row));
}

void MeasureTool::beginDrag() {
  if (document_) document_->beginGesture();
}

void MeasureTool::endDrag(int row) {
  if (document_) document_->endGesture("Move Point of " + nameAt(row));
}

void MeasureTool::setGrabbed(int row, int index) {
  grabbed_ = {row, index};
  redraw();
}

// ---- drawing ----------------------------------------------------------------------------

namespace {

struct Shape {
  std::vector<core::Vec3> points;
  std::string label;
  bool selected;
  int grabbed;  // the index of the point being dragged, or -1
};

// What an MPR pane's slice shows: its plane, and the half slice step a point may lie off it.
struct SliceShown {
  core::Vec3 origin, normal;
  double toleranceMm;
  bool shows(const core::Vec3& p) const { return std::abs(dot(p - origin, normal)) <= toleranceMm; }
};

SliceShown sliceShownBy(const MprView& view) {
  vtkMatrix4x4* m = view.sliceToLps();
  return {{m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3)},
          {m->GetElement(0, 2), m->GetElement(1, 2), m->GetElement(2, 2)},
          0.5 * view.sliceStepMm()};  // what this slice stands for
}

std::vector<Shape> shapesOf(const MeasureTool& tool, std::array<int, 2> grabbed) {
  std::vector<Shape> shapes;
  for (int row = 0; row < tool.count(); ++row)
    if (tool.onSeries(row))
      shapes.push_back({tool.pointsAt(row), labelOf(tool.nameAt(row).toStdString(), tool.valueTextAt(row)),
                        row == tool.selected(), row == grabbed[0] ? grabbed[1] : -1});
  if (!tool.pendingPoints().empty()) shapes.push_back({tool.pendingPoints(), "", true, -1});
  return shapes;
}

}  // namespace

void MeasureTool::updatePane(int pane) {
  MprView* view = mpr_[size_t(pane)];
  std::vector<render::MeasureGeometry> drawn;
  if (view->hasVolume()) {
    const SliceShown slice = sliceShownBy(*view);
    for (const Shape& s : shapesOf(*this, grabbed_)) {
      render::MeasureGeometry g = render::measureOnPlane(s.points, s.label, slice.origin, slice.normal, slice.toleranceMm, s.grabbed);
      g.selected = s.selected;
      if (!g.points.empty()) drawn.push_back(std::move(g));
    }
  }
  mprOverlays_[size_t(pane)]->show(drawn);
}

std::vector<std::array<int, 2>> MeasureTool::pointsShownIn(const MprView& pane) const {
  std::vector<std::array<int, 2>> shown;
  if (!pane.hasVolume()) return shown;
  const SliceShown slice = sliceShownBy(pane);
  for (int row = 0; row < count(); ++row) {
    if (!onSeries(row)) continue;
    const std::vector<core::Vec3> points = pointsAt(row);
    for (size_t i = 0; i < points.size(); ++i)
      if (slice.shows(points[i])) shown.push_back({row, int(i)});
  }
  return shown;
}

void MeasureTool::redraw() {
  std::vector<render::MeasureGeometry> whole;
  if (series_)
    for (const Shape& s : shapesOf(*this, grabbed_)) {
      whole.push_back(render::wholeMeasure(s.points, s.label, s.grabbed));
      whole.back().selected = s.selected;
    }
  dvrOverlay_->show(whole);
  for (int i = 0; i < 3; ++i) updatePane(i);
  scheduleRender();
}

void MeasureTool::scheduleRender() {
  // One render of each pane per event-loop turn, as the panes themselves do.
  if (renderPending_) return;
  renderPending_ = true;
  QTimer::singleShot(0, this, [this] {
    renderPending_ = false;
    // While a point is dragged the 3D view follows only if it renders at drag speed (a GPU);
    // on llvmpipe a full DVR frame per mouse move would make the drag lag, so it follows on release.
    if (grabbed_[0] < 0 || dvr_->lastRenderSeconds() < kLiveDvrSeconds) dvr_->render();
    for (MprView* m : mpr_) m->vtkWidget()->renderWindow()->Render();
  });
}

// ---- mouse --------------------------------------------------------------------------------

bool MeasureTool::eventFilter(QObject* watched, QEvent* event) {
  if (!active()) return false;
  const QEvent::Type type = event->type();
  if (type == QEvent::KeyPress && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    if (pending_.empty()) setKind(Kind::None);
    else {
      pending_.clear();
      redraw();
    }
    return true;
  }
  if (type != QEvent::MouseButtonPress && type != QEvent::MouseButtonDblClick && type != QEvent::MouseButtonRelease)
    return false;
  auto* mouse = static_cast<QMouseEvent*>(event);
  if (mouse->button() != Qt::LeftButton) return false;
  if (watched == dvr_->vtkWidget()) {
    // A quick second click in the 3D view is a point, not "maximise the pane".
    if (type != QEvent::MouseButtonDblClick) return false;
    placeAtDvr(mouse->localPos());
    return true;
  }
  const auto it = std::find_if(mpr_.begin(), mpr_.end(), [watched](MprView* m) { return m->vtkWidget() == watched; });
  if (it == mpr_.end()) return false;
  const size_t i = size_t(it - mpr_.begin());
  // The left button places points while a tool is on (no window/level drag, no crosshair
  // move); right and middle drags, the wheel and keys stay the pane's.
  if (type == QEvent::MouseButtonRelease) {
    if (pressed_[i] && (mouse->pos() - pressPos_[i]).manhattanLength() <= kClickSlopPx) placeAtMpr(*it, mouse->pos());
    pressed_[i] = false;
  } else {
    pressed_[i] = true;
    pressPos_[i] = mouse->pos();
  }
  return true;
}

}  // namespace ui
