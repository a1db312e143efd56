// The curve being read (docs/trace.md): a polyline through control points in LPS mm, drawn
// in the 3D view (render::CurveOverlay, a tube and spheres) and in each MPR pane where it
// passes near the slice (redrawn on MprView::planeChanged). A left-drag on a control point
// shown in an MPR pane moves it in that slice plane; every move emits curveChanged(), so the
// CPR follows live. A traced curve becomes control points every kControlSpacingMm along it.
// Saved and opened as a Slicer Curve markup (markups/curve_markup.h). Event filters on the
// panes' vtkWidget()s, installed after the panes' own, take only drags that start on a point.
#pragma once
#include <QObject>
#include <QPoint>
#include <array>
#include <memory>
#include <vector>

#include "picking/polyline.h"

namespace render {
class CurveOverlay;
}

namespace ui {

class DvrView;
class MprView;
struct OpenSeries;

class CurveEditor : public QObject {
  Q_OBJECT
 public:
  static constexpr double kControlSpacingMm = 5.0;  // sagitta 0.2 mm on a 15 mm radius bend
  static constexpr double kSlabHalfMm = 5.0;        // the MPR panes show the curve within this
  static constexpr double kGrabPx = 8.0;            // a press this close to a point grabs it

  CurveEditor(DvrView* dvr, std::array<MprView*, 3> mpr, QObject* parent);
  ~CurveEditor() override;

  void setSeries(std::shared_ptr<const OpenSeries> series);  // forgets the curve
  void setTracedCurve(const picking::Polyline& curve);         // resampled into control points
  void setControlPoints(const picking::Polyline& points);      // at least two, or clears
  void clear();
  bool hasCurve() const { return points_.size() >= 2; }
  const picking::Polyline& controlPoints() const { return points_; }  // also the curve

  // Slicer Curve markup files. open: a bad file leaves the curve as it was.
  bool save(const QString& path, QString* error) const;
  bool open(const QString& path, QString* error);

  // The control point of this pane within kGrabPx of a widget position, or -1.
  int controlPointAt(MprView* pane, const QPoint& widgetPos) const;
  void moveControlPoint(int index, const picking::Vec3& lps);  // as a drag does

 signals:
  void curveChanged();  // a new curve, a drag step, or cleared

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void redraw();
  void redrawPane(int pane);
  MprView* paneOf(QObject* widget) const;

  DvrView* dvr_;
  std::array<MprView*, 3> mpr_;
  std::shared_ptr<const OpenSeries> series_;
  picking::Polyline points_;
  std::unique_ptr<render::CurveOverlay> dvrOverlay_;
  std::array<std::unique_ptr<render::CurveOverlay>, 3> mprOverlays_;
  MprView* dragPane_ = nullptr;
  int dragIndex_ = -1;
};

}  // namespace ui
