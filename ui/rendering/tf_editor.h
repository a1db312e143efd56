// Compact scalar-opacity editor drawn over the volume's histogram (log counts).
// Drag a point to move it, double-click to add one, right-click to remove one (two stay).
// The colour ramp of the transfer function is shown as a strip under the plot, its stops
// marked: click a stop to change its colour (tfColourDialog), double-click the strip to add
// one, right-click a stop to remove it (one stays).
#pragma once
#include <QWidget>
#include <vector>

#include "picking/transfer_function.h"

namespace io { struct Volume; }

namespace ui {

// Voxel-value histogram: counts per equal-width bin over [minValue, maxValue].
struct Histogram {
  double minValue = 0, maxValue = 1;
  std::vector<double> counts;
};
Histogram computeHistogram(const io::Volume& volume, int bins = 256);

class TfEditor : public QWidget {
  Q_OBJECT
 public:
  explicit TfEditor(QWidget* parent = nullptr);
  void setHistogram(const Histogram& histogram);
  void setTransferFunction(const picking::TransferFunction& tf);
  const picking::PiecewiseLinear& opacity() const { return tf_.scalarOpacity; }
  bool dragging() const { return dragged_ >= 0; }  // an opacity point follows the mouse
  QSize sizeHint() const override { return {320, 150}; }

 signals:
  void opacityEdited(const picking::PiecewiseLinear& opacity);
  void colourEdited(const std::vector<std::array<double, 4>>& colour);
  // A drag of a point: the edits between them are one change of the document.
  void dragStarted();
  void dragFinished();

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;

 private:
  QRectF plotRect() const;
  double valueAt(double xPx) const;
  double xAt(double value) const;
  QPointF pointPx(const std::array<double, 2>& p) const;
  int pointNear(const QPointF& pos) const;
 public:
  QRectF colourStripRect() const;
  int colourStopNear(const QPointF& pos) const;
  double xOfValue(double value) const { return xAt(value); }
  QPointF opacityPointAt(size_t index) const { return pointPx(tf_.scalarOpacity.points.at(index)); }  // drawn here
 private:
  void editColourStop(int index);
  void sortAndEmit();

  Histogram histogram_;
  picking::TransferFunction tf_;
  double minValue_ = -1000, maxValue_ = 3000;  // the editor's value axis
  int dragged_ = -1;
};

}  // namespace ui
