// The curve being read (docs/trace.md): a polyline through control points in LPS mm, drawn
// in the 3D view (render::CurveOverlay, a tube and spheres) and in each MPR pane where it
// passes near the slice (redrawn on MprView::planeChanged). In an MPR pane: a left-drag on a
// shown control point moves it in that slice plane; Shift+left on a shown segment inserts a
// point there, and beyond an end appends one (both dragged on at once); a right-click on a
// point removes it (a curve keeps two); hovering, the cursor shows a point to move or (Shift)
// where a point would be added. Every change emits curveChanged(), so the CPR follows live. A
// traced curve becomes control points every kControlSpacingMm along it. Saved and opened as a
// Slicer Curve markup (markups/curve_markup.h). Event filters on the panes' vtkWidget()s,
// installed after the panes' own, take only the presses meant for the curve. The curve is the
// study document's (ui/document): every edit is an undoable step of it (a drag one step),
// and what is drawn is what the document holds, on this series' Frame of Reference.
#pragma once
#include <QObject>
#include <QPoint>
#include <QString>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "picking/polyline.h"

namespace render {
class CurveOverlay;
}

class QMouseEvent;

namespace ui {

class DvrView;
class MprView;
struct OpenSeries;
class StudyDocument;

class CurveEditor : public QObject {
  Q_OBJECT
 public:
  static constexpr double kControlSpacingMm = 5.0;  // sagitta 0.2 mm on a 15 mm radius bend
  static constexpr double kSlabHalfMm = 5.0;        // the MPR panes show the curve within this
  static constexpr double kExtendPx = 80.0;         // Shift+press beyond an end, up to this far

  CurveEditor(DvrView* dvr, std::array<MprView*, 3> mpr, QObject* parent);
  ~CurveEditor() override;

  void setSeries(std::shared_ptr<const OpenSeries> series);
  // The open study's document: the curve shown is its curve (none when it lies in another
  // Frame of Reference), and every edit below is a step of it.
  void setDocument(StudyDocument* document);
  void setTracedCurve(const picking::Polyline& curve);         // resampled into control points
  void setControlPoints(const picking::Polyline& points);      // at least two, or clears
  void clear();
  bool hasCurve() const { return points_.size() >= 2; }
  const picking::Polyline& controlPoints() const { return points_; }  // also the curve

  // Slicer Curve markup files. open: a bad file leaves the curve as it was.
  bool save(const QString& path, QString* error) const;
  bool open(const QString& path, QString* error);

  // The control point of this pane within kGrabPx (ui/views/pane_grab.h) of a widget position, or -1.
  int controlPointAt(MprView* pane, const QPoint& widgetPos) const;
  void moveControlPoint(int index, const picking::Vec3& lps);  // as a drag does
  // Shift+press at a widget position: a point inserted on the nearest shown segment within
  // kGrabPx, or appended at the slice point when the nearest shown part of the curve is an
  // end within kExtendPx. The new point's index, or -1 (the press is then the pane's).
  int addPointAt(MprView* pane, const QPoint& widgetPos);
  // Removes a control point unless the curve would go below two (a message says why).
  bool removeControlPoint(int index);

 signals:
  void curveChanged();  // a new curve, a point added, moved or removed, or cleared
  void message(const QString& text, int timeoutMs);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // The nearest point to a widget position, on screen, of the curve's segments as the pane
  // shows them (their parts within the slab): segment i runs from point i to i+1, t along it.
  struct SegmentHit {
    int segment = -1;
    double t = 0, px = 0;
  };
  int paneIndex(const MprView* pane) const;  // 0-2 when the curve can be edited there, else -1
  SegmentHit nearestShownSegment(const MprView& pane, const QPoint& widgetPos) const;
  // Where a Shift+press would add a point (addPointAt), without adding it.
  bool pointToAdd(MprView* pane, const QPoint& widgetPos, int* index, picking::Vec3* lps) const;
  int insertPoint(int index, const picking::Vec3& lps);
  void showCursor(MprView* pane, const QMouseEvent& e) const;  // move over a point, + where Shift adds
  bool pressLeft(MprView* pane, const QMouseEvent& e);
  void syncFromDocument();
  void commit(const picking::Polyline& points, const QString& what);  // a step, or a gesture's update
  std::string frameOfReference() const;  // the series'
  void redraw();
  bool cutPane(int pane);  // the overlay cut by the pane's plane; false without a volume
  void redrawPane(int pane);  // ... and the pane drawn now (after a curve edit)
  MprView* paneOf(QObject* widget) const;

  DvrView* dvr_;
  std::array<MprView*, 3> mpr_;
  std::shared_ptr<const OpenSeries> series_;
  StudyDocument* document_ = nullptr;
  picking::Polyline points_;  // the document's curve as shown (empty: none, or not on this series)
  bool forceRedraw_ = false;  // the next sync redraws even an unchanged curve (a new series)
  std::unique_ptr<render::CurveOverlay> dvrOverlay_;
  std::array<std::unique_ptr<render::CurveOverlay>, 3> mprOverlays_;
  MprView* dragPane_ = nullptr;
  int dragIndex_ = -1;
  MprView* removePane_ = nullptr;  // a right press on a point: removed if released as a click
  int removeIndex_ = -1;
  QPoint removePressPos_;
};

}  // namespace ui
