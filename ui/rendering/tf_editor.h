// Compact scalar-opacity editor drawn over the volume's histogram (log counts).
// Drag a point to move it, double-click to add one, right-click to remove one (two stay).
// The colour ramp of the transfer function is shown as a strip under the plot, its stops
// marked: click a stop to change its colour (tfColourDialog, the 3D view following the colour
// chosen at its level of detail; Cancel puts the old one back), drag a stop along the strip to
// move it, double-click the strip to add one, right-click a stop to remove it (one stays).
// A drag, or one visit of the dialog, is one edit (dragStarted .. dragFinished).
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
  // An opacity point or colour stop follows the mouse, or the colour dialog previews: the
  // 3D view draws these edits at its level of detail.
  bool dragging() const { return dragged_ >= 0 || colourDragging_ || previewing_; }
  QSize sizeHint() const override { return {320, 150}; }

 signals:
  void opacityEdited(const picking::PiecewiseLinear& opacity);
  void colourEdited(const std::vector<std::array<double, 4>>& colour);
  // A drag of a point or stop, or the colour dialog's visit: the edits between them are one
  // change of the document, named `what` ("Edit Opacity", "Edit Colour").
  void dragStarted();
  void dragFinished(const QString& what);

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
  void moveColourStop(double xPx);

  int pressedStop_ = -1;  // the colour stop under the last left press
  QPointF pressedAt_;
  bool colourDragging_ = false;  // that stop follows the mouse
  bool previewing_ = false;      // the colour dialog is open

  Histogram histogram_;
  picking::TransferFunction tf_;
  double minValue_ = -1000, maxValue_ = 3000;  // the editor's value axis
  int dragged_ = -1;
};

}  // namespace ui
