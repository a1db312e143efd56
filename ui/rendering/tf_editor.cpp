#include "ui/rendering/tf_editor.h"

#include <QApplication>
#include <QColorDialog>

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "io/volume.h"

namespace ui {

namespace {
constexpr double kGrabRadiusPx = 7;

template <typename T>
Histogram histogramOf(const io::VoxelVector<T>& voxels, int bins, const io::Rescale& rescale) {
  Histogram h;
  h.counts.assign(static_cast<size_t>(bins), 0.0);
  bool any = false;
  double lo = 0, hi = 0;
  for (T v : voxels) {
    const double d = static_cast<double>(v);
    if (!std::isfinite(d)) continue;
    if (!any) { lo = hi = d; any = true; }
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  if (!any) return h;
  if (hi <= lo) hi = lo + 1;
  // Binned in voxel units; the rescale is linear, so only the axis needs it.
  h.minValue = rescale.value(lo);
  h.maxValue = rescale.value(hi);
  const double scale = bins / (hi - lo);
  for (T v : voxels) {
    const double d = static_cast<double>(v);
    if (!std::isfinite(d)) continue;
    const int b = std::min(bins - 1, static_cast<int>((d - lo) * scale));
    h.counts[static_cast<size_t>(b)] += 1;
  }
  return h;
}

// int16 voxels take 65,536 values: one pass counts each value, and the bins are filled from
// those counts with the same rule as above (the same histogram, about 6x faster on a CT).
Histogram histogramOf(const io::VoxelVector<int16_t>& voxels, int bins, const io::Rescale& rescale) {
  std::vector<uint64_t> perValue(65536, 0);
  for (int16_t v : voxels) ++perValue[static_cast<uint16_t>(v)];
  Histogram h;
  h.counts.assign(static_cast<size_t>(bins), 0.0);
  int lo = 32768, hi = -32769;
  for (int v = -32768; v <= 32767; ++v)
    if (perValue[static_cast<uint16_t>(v)]) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi < lo) return h;
  const double dlo = lo, dhi = hi > lo ? double(hi) : dlo + 1;
  h.minValue = rescale.value(dlo);
  h.maxValue = rescale.value(dhi);
  const double scale = bins / (dhi - dlo);
  for (int v = lo; v <= hi; ++v)
    if (const uint64_t n = perValue[static_cast<uint16_t>(v)])
      h.counts[static_cast<size_t>(std::min(bins - 1, static_cast<int>((v - dlo) * scale)))] += double(n);
  return h;
}
}  // namespace

Histogram computeHistogram(const io::Volume& volume, int bins) {
  return volume.type == core::VoxelType::Int16 ? histogramOf(volume.int16Voxels, bins, volume.rescale)
                                               : histogramOf(volume.floatVoxels, bins, volume.rescale);
}

TfEditor::TfEditor(QWidget* parent) : QWidget(parent) {
  setMinimumSize(200, 110);
  setMouseTracking(false);
  setToolTip("Opacity over the histogram: drag a point, double-click to add, right-click to remove");
}

void TfEditor::setHistogram(const Histogram& histogram) {
  histogram_ = histogram;
  minValue_ = histogram.minValue;
  maxValue_ = histogram.maxValue > histogram.minValue ? histogram.maxValue : histogram.minValue + 1;
  update();
}

void TfEditor::setTransferFunction(const picking::TransferFunction& tf) {
  tf_ = tf;
  update();
}

QRectF TfEditor::plotRect() const {
  // Below the plot: the colour strip (10 px) and the value labels (one text line).
  return QRectF(rect()).adjusted(6, 6, -6, -(16 + fontMetrics().height()));
}

double TfEditor::xAt(double value) const {
  const QRectF r = plotRect();
  return r.left() + (value - minValue_) / (maxValue_ - minValue_) * r.width();
}

double TfEditor::valueAt(double xPx) const {
  const QRectF r = plotRect();
  return minValue_ + (xPx - r.left()) / r.width() * (maxValue_ - minValue_);
}

QPointF TfEditor::pointPx(const std::array<double, 2>& p) const {
  const QRectF r = plotRect();
  return {xAt(p[0]), r.bottom() - p[1] * r.height()};
}

int TfEditor::pointNear(const QPointF& pos) const {
  const auto& pts = tf_.scalarOpacity.points;
  int best = -1;
  double bestD = kGrabRadiusPx;
  for (size_t i = 0; i < pts.size(); ++i) {
    const QPointF d = pointPx(pts[i]) - pos;
    const double dist = std::hypot(d.x(), d.y());
    if (dist <= bestD) { bestD = dist; best = static_cast<int>(i); }
  }
  return best;
}

QRectF TfEditor::colourStripRect() const {
  const QRectF r = plotRect();
  return QRectF(r.left(), r.bottom() + 4, r.width(), 10);
}

int TfEditor::colourStopNear(const QPointF& pos) const {
  const QRectF strip = colourStripRect().adjusted(0, -4, 0, 4);
  if (!strip.contains(pos)) return -1;
  int best = -1;
  double bestD = kGrabRadiusPx;
  for (size_t i = 0; i < tf_.color.size(); ++i) {
    const double d = std::abs(xAt(tf_.color[i][0]) - pos.x());
    if (d <= bestD) { bestD = d; best = static_cast<int>(i); }
  }
  return best;
}

void TfEditor::editColourStop(int index) {
  const std::array<double, 4> old = tf_.color[static_cast<size_t>(index)];
  auto* dialog = new QColorDialog(QColor::fromRgbF(std::clamp(old[1], 0.0, 1.0), std::clamp(old[2], 0.0, 1.0),
                                                   std::clamp(old[3], 0.0, 1.0)), this);
  dialog->setObjectName("tfColourDialog");
  dialog->setWindowTitle("Colour at " + QString::number(old[0], 'g', 5));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  const auto setColour = [this, index](const QColor& q) {
    if (index >= static_cast<int>(tf_.color.size())) return;
    auto& stop = tf_.color[static_cast<size_t>(index)];
    stop = {stop[0], q.redF(), q.greenF(), q.blueF()};
    update();
    emit colourEdited(tf_.color);
  };
  // The view follows the colour as it is chosen, coarsely; the visit is one edit.
  previewing_ = true;
  emit dragStarted();
  connect(dialog, &QColorDialog::currentColorChanged, this, setColour);
  connect(dialog, &QColorDialog::finished, this, [this, index, old, dialog](int result) {
    previewing_ = false;
    if (index < static_cast<int>(tf_.color.size())) {
      auto& stop = tf_.color[static_cast<size_t>(index)];
      const QColor q = dialog->selectedColor();
      stop = result == QDialog::Accepted ? std::array<double, 4>{stop[0], q.redF(), q.greenF(), q.blueF()} : old;
    }
    update();
    emit colourEdited(tf_.color);  // drawn still: the preview is over
    emit dragFinished("Edit Colour");
  });
  dialog->open();
}

// The pressed stop follows the mouse between its neighbours (stops stay in value order).
void TfEditor::moveColourStop(double xPx) {
  auto& c = tf_.color;
  const size_t i = static_cast<size_t>(pressedStop_);
  const QRectF r = plotRect();
  double value = valueAt(std::clamp(xPx, r.left(), r.right()));
  if (i > 0) value = std::max(value, c[i - 1][0]);
  if (i + 1 < c.size()) value = std::min(value, c[i + 1][0]);
  c[i][0] = value;
  update();
  emit colourEdited(c);
}

void TfEditor::sortAndEmit() {
  auto& pts = tf_.scalarOpacity.points;
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  update();
  emit opacityEdited(tf_.scalarOpacity);
}

void TfEditor::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), QColor(30, 30, 34));
  const QRectF r = plotRect();
  // Histogram, log counts so that small tissue peaks beside the air peak stay visible.
  if (!histogram_.counts.empty()) {
    double maxLog = 0;
    for (double c : histogram_.counts) maxLog = std::max(maxLog, std::log1p(c));
    const double bw = r.width() / static_cast<double>(histogram_.counts.size());
    for (size_t i = 0; i < histogram_.counts.size(); ++i) {
      const double h = maxLog > 0 ? std::log1p(histogram_.counts[i]) / maxLog * r.height() : 0;
      painter.fillRect(QRectF(r.left() + i * bw, r.bottom() - h, bw + 0.5, h), QColor(80, 80, 90));
    }
  }
  // Colour strip.
  const auto& colour = tf_.color;
  if (!colour.empty()) {
    QLinearGradient g(r.left(), 0, r.right(), 0);
    for (const auto& c : colour) {
      const double t = std::clamp((c[0] - minValue_) / (maxValue_ - minValue_), 0.0, 1.0);
      g.setColorAt(t, QColor::fromRgbF(std::clamp(c[1], 0.0, 1.0), std::clamp(c[2], 0.0, 1.0),
                                       std::clamp(c[3], 0.0, 1.0)));
    }
    painter.fillRect(colourStripRect(), g);
    painter.setPen(QPen(QColor(255, 255, 255), 1.5));
    for (const auto& c : colour) {  // the stops
      const double x = xAt(std::clamp(c[0], minValue_, maxValue_));
      painter.drawLine(QPointF(x, r.bottom() + 2), QPointF(x, r.bottom() + 16));
    }
  }
  // Opacity polyline, extended flat to both ends (clamped like vtkPiecewiseFunction).
  const auto& pts = tf_.scalarOpacity.points;
  if (!pts.empty()) {
    QPainterPath path;
    path.moveTo(r.left(), pointPx(pts.front()).y());
    for (const auto& p : pts) path.lineTo(pointPx(p));
    path.lineTo(r.right(), pointPx(pts.back()).y());
    painter.setPen(QPen(QColor(255, 255, 255), 1.5));
    painter.drawPath(path);
    painter.setBrush(QColor(255, 200, 60));
    for (const auto& p : pts) painter.drawEllipse(pointPx(p), 4, 4);
  }
  painter.setPen(QColor(180, 180, 180));
  const QRectF labels(r.left(), r.bottom() + 14, r.width(), height() - r.bottom() - 14);
  painter.drawText(labels, Qt::AlignLeft | Qt::AlignVCenter, QString::number(minValue_, 'f', 0));
  painter.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, QString::number(maxValue_, 'f', 0));
}

void TfEditor::mousePressEvent(QMouseEvent* e) {
  const int stop = colourStopNear(e->localPos());
  if (stop >= 0) {
    if (e->button() == Qt::RightButton && tf_.color.size() > 1) {
      tf_.color.erase(tf_.color.begin() + stop);
      update();
      emit colourEdited(tf_.color);
    } else if (e->button() == Qt::LeftButton) {
      pressedStop_ = stop;  // a click opens its colour, a drag moves it (on release / move)
      pressedAt_ = e->localPos();
    }
    return;
  }
  const int i = pointNear(e->localPos());
  if (e->button() == Qt::RightButton) {
    if (i >= 0 && tf_.scalarOpacity.points.size() > 2) {
      tf_.scalarOpacity.points.erase(tf_.scalarOpacity.points.begin() + i);
      sortAndEmit();
    }
    return;
  }
  dragged_ = e->button() == Qt::LeftButton ? i : -1;
  if (dragged_ >= 0) emit dragStarted();
}

void TfEditor::mouseMoveEvent(QMouseEvent* e) {
  if (pressedStop_ >= 0) {
    if (!colourDragging_ && std::abs(e->localPos().x() - pressedAt_.x()) < QApplication::startDragDistance()) return;
    if (!colourDragging_) {
      colourDragging_ = true;
      emit dragStarted();
    }
    moveColourStop(e->localPos().x());
    return;
  }
  if (dragged_ < 0) return;
  const QRectF r = plotRect();
  auto& p = tf_.scalarOpacity.points[static_cast<size_t>(dragged_)];
  p[0] = valueAt(std::clamp(e->localPos().x(), r.left(), r.right()));
  p[1] = std::clamp((r.bottom() - e->localPos().y()) / r.height(), 0.0, 1.0);
  const double value = p[0];
  sortAndEmit();
  // Sorting may have reordered the dragged point; keep following it.
  const auto& pts = tf_.scalarOpacity.points;
  for (size_t k = 0; k < pts.size(); ++k)
    if (pts[k][0] == value) dragged_ = static_cast<int>(k);
}

void TfEditor::mouseReleaseEvent(QMouseEvent*) {
  const int stop = pressedStop_;
  pressedStop_ = -1;
  if (colourDragging_) {
    colourDragging_ = false;
    emit colourEdited(tf_.color);  // the last frame is drawn still
    emit dragFinished("Edit Colour");
  } else if (stop >= 0) {
    editColourStop(stop);
  }
  if (dragged_ >= 0) emit dragFinished("Edit Opacity");
  dragged_ = -1;
}

void TfEditor::mouseDoubleClickEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton && colourStripRect().adjusted(0, -4, 0, 4).contains(e->localPos())) {
    if (colourStopNear(e->localPos()) >= 0) return;
    // A new stop with the colour the ramp has there (white where the TF has none).
    const double value = valueAt(e->localPos().x());
    std::array<double, 4> stop{value, 1, 1, 1};
    auto& c = tf_.color;
    if (!c.empty()) {
      const auto hi = std::lower_bound(c.begin(), c.end(), value, [](const auto& a, double v) { return a[0] < v; });
      if (hi == c.begin()) stop = {value, c.front()[1], c.front()[2], c.front()[3]};
      else if (hi == c.end()) stop = {value, c.back()[1], c.back()[2], c.back()[3]};
      else {
        const auto& a = *(hi - 1);
        const double t = ((*hi)[0] - a[0]) > 0 ? (value - a[0]) / ((*hi)[0] - a[0]) : 0;
        for (int k = 1; k < 4; ++k) stop[size_t(k)] = a[size_t(k)] + t * ((*hi)[size_t(k)] - a[size_t(k)]);
      }
    }
    c.insert(std::lower_bound(c.begin(), c.end(), value, [](const auto& a, double v) { return a[0] < v; }), stop);
    update();
    emit colourEdited(c);
    return;
  }
  if (e->button() != Qt::LeftButton || pointNear(e->localPos()) >= 0) return;
  const QRectF r = plotRect();
  const double y = std::clamp((r.bottom() - e->localPos().y()) / r.height(), 0.0, 1.0);
  tf_.scalarOpacity.points.push_back({valueAt(e->localPos().x()), y});
  sortAndEmit();
}

}  // namespace ui
