#include "ui/measure/profile_plot.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace ui {

namespace {
// Each derivative is scaled to fill the plot height: only its sign changes and relative
// shape matter for reading the intervals, as in the paper's figures.
double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  return m > 0 ? m : 1;
}
}  // namespace

ProfilePlot::ProfilePlot(QWidget* parent) : QWidget(parent) {
  setMinimumSize(240, 140);
  setAutoFillBackground(true);
  QPalette p = palette();
  p.setColor(QPalette::Window, QColor(24, 24, 28));
  setPalette(p);
}

void ProfilePlot::setProfile(const picking::Profile& profile, const std::vector<ProfileMarker>& markers,
                             double entryMm) {
  profile_ = profile;
  markers_ = markers;
  entryMm_ = entryMm;
  // Most of a ray is empty air; show where A rises (1e-3 to 99.9 % of its final value),
  // the intervals and every method's pick, with a margin.
  const std::vector<double>& s = profile_.s;
  const std::vector<double>& a = profile_.A;
  if (s.size() < 2 || a.size() != s.size()) {
    update();
    return;
  }
  const double finalA = a.back();
  double lo = s.back(), hi = s.front();
  for (size_t i = 0; i < s.size(); ++i) {
    if (a[i] > 1e-3 * finalA && a[i] < 0.999 * finalA) {
      lo = std::min(lo, s[i]);
      hi = std::max(hi, s[i]);
    }
  }
  for (const picking::Interval& in : profile_.intervals) {
    lo = std::min(lo, in.s0);
    hi = std::max(hi, in.s1);
  }
  for (const ProfileMarker& m : markers_) {
    if (!m.hit) continue;
    lo = std::min(lo, m.sMm);
    hi = std::max(hi, m.sMm);
  }
  if (hi <= lo) {
    lo = s.front();
    hi = s.back();
  }
  const double margin = 0.08 * (hi - lo) + 1e-6;
  viewS0_ = std::max(s.front(), lo - margin);
  viewS1_ = std::min(s.back(), hi + margin);
  if (viewS1_ <= viewS0_) viewS1_ = viewS0_ + 1;
  update();
}

void ProfilePlot::clear() {
  profile_ = {};
  markers_.clear();
  update();
}

void ProfilePlot::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics fm = painter.fontMetrics();
  const QRectF plot = QRectF(rect()).adjusted(40, fm.height() + 8, -10, -(fm.height() + 10));
  painter.setPen(QColor(200, 200, 200));
  if (profile_.s.size() < 2 || plot.width() < 10 || plot.height() < 10) {
    painter.drawText(rect(), Qt::AlignCenter, "Click the 3D view to see the ray profile");
    return;
  }
  const std::vector<double>& s = profile_.s;
  const double s0 = viewS0_, s1 = viewS1_;
  const auto xOf = [&](double sv) { return plot.left() + (sv - s0) / (s1 - s0) * plot.width(); };
  // A in [0,1] uses the full height; the derivatives are centred on the mid line.
  const auto yOfA = [&](double a) { return plot.bottom() - a * plot.height(); };
  const auto yOfSigned = [&](double v, double scale) { return plot.center().y() - 0.5 * v / scale * plot.height(); };

  for (size_t i = 0; i < profile_.intervals.size(); ++i) {
    const picking::Interval& in = profile_.intervals[i];
    const bool chosen = static_cast<int>(i) == profile_.chosen;
    const QRectF band(QPointF(xOf(in.s0), plot.top()), QPointF(xOf(in.s1), plot.bottom()));
    painter.fillRect(band, chosen ? QColor(255, 200, 60, 90) : QColor(120, 120, 160, 60));
  }

  painter.setClipRect(plot.adjusted(-1, -1, 1, 1));
  painter.setPen(QColor(90, 90, 90));
  painter.drawRect(plot);
  painter.drawLine(QPointF(plot.left(), plot.center().y()), QPointF(plot.right(), plot.center().y()));

  const auto drawCurve = [&](const std::vector<double>& v, const QColor& colour, auto yOf) {
    QPainterPath path;
    bool started = false;
    for (size_t i = 0; i < s.size() && i < v.size(); ++i) {
      if (!std::isfinite(v[i])) continue;
      const QPointF p(xOf(s[i]), yOf(v[i]));
      if (!started) path.moveTo(p); else path.lineTo(p);
      started = true;
    }
    painter.setPen(QPen(colour, 1.6));
    painter.drawPath(path);
  };
  const double dScale = maxAbs(profile_.dA), ddScale = maxAbs(profile_.ddA);
  drawCurve(profile_.ddA, QColor(120, 200, 120), [&](double v) { return yOfSigned(v, ddScale); });
  drawCurve(profile_.dA, QColor(240, 120, 80), [&](double v) { return yOfSigned(v, dScale); });
  drawCurve(profile_.A, QColor(90, 170, 255), yOfA);

  // Method markers: dashed vertical lines with their names, staggered so they stay legible.
  int row = 0;
  for (const ProfileMarker& m : markers_) {
    if (!m.hit) continue;
    const double x = xOf(m.sMm);
    painter.setPen(QPen(m.method == "wysiwyp" ? QColor(255, 220, 80) : QColor(230, 230, 230), 1, Qt::DashLine));
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    painter.setPen(QColor(230, 230, 230));
    const double textWidth = fm.horizontalAdvance(m.method);
    const double textX = x + 3 + textWidth > plot.right() ? x - 3 - textWidth : x + 3;
    painter.drawText(QPointF(textX, plot.top() + fm.ascent() + (row % 6) * fm.height()), m.method);
    ++row;
  }

  // Legend and axis labels.
  painter.setClipping(false);
  int x = static_cast<int>(plot.left());
  const auto legend = [&](const QString& text, const QColor& colour) {
    painter.setPen(colour);
    painter.drawText(QPointF(x, fm.ascent() + 2), text);
    x += fm.horizontalAdvance(text) + 14;
  };
  legend("A (accumulated opacity)", QColor(90, 170, 255));
  legend("A'", QColor(240, 120, 80));
  legend("A''", QColor(120, 200, 120));
  legend("intervals", QColor(150, 150, 190));
  legend("chosen", QColor(255, 200, 60));
  painter.setPen(QColor(200, 200, 200));
  painter.drawText(QPointF(4, plot.top() + fm.ascent()), "1");
  painter.drawText(QPointF(4, plot.bottom()), "0");
  const QString range = QString("depth into the volume: %1 mm to %2 mm")
                            .arg(s0 - entryMm_, 0, 'f', 1)
                            .arg(s1 - entryMm_, 0, 'f', 1);
  painter.drawText(QPointF(plot.left(), height() - 4), range);
}

}  // namespace ui
