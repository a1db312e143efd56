// Click-to-slice (docs/ui.md): a click in the 3D view casts the pixel's ray, picks with the
// chosen method on the open series' scene, and on a hit shows a view-aligned slice through
// the point in the 3D view and moves every MPR crosshair there. A second click on the same
// spot (render/click_spot.h), or any click while the volume is hidden, hides or shows the
// volume instead. Keeps the last pick (for the same-spot test and tests); every hit is a pick
// of the study's document (ui/document: one undoable step), which File > Export Picks writes.
#pragma once
#include <QObject>
#include <QPointF>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "markups/markups.h"
#include "render/click_spot.h"
#include "ui/document/document_state.h"
#include "ui/pick/pick_report.h"

namespace ui {

class DvrView;
class MprView;
class PickMethodChoice;
class ProfilePlot;
class StudyDocument;
struct OpenSeries;

class ClickToSlice : public QObject {
  Q_OBJECT
 public:
  ClickToSlice(DvrView* dvr, std::array<MprView*, 3> mpr, ProfilePlot* profile, const PickMethodChoice* choice,
               QObject* parent);

  void setSeries(std::shared_ptr<const OpenSeries> series);  // forgets the last pick
  void setDocument(StudyDocument* document);                 // where picks go
  void click(const QPointF& logicalPos);
  // After a change of scene or method: the same click may now pick something else.
  void forgetLastPick() { lastPick_.reset(); }

  const std::optional<PickReport>& lastPick() const { return lastPick_; }
  // The document's picks on this series' Frame of Reference (what an export of this series
  // holds), and how each was made (ui::PickHow), one per pick.
  std::vector<markups::Point> picks() const;
  std::vector<PickHow> picksHow() const;
  void clearPicks();  // one undoable step

 signals:
  void volumeShownRequested(bool shown);  // the same spot again, or a click on the hidden volume
  void picked(const QString& summary);    // every pick, hit or not (pickSummary)
  void message(const QString& text, int timeoutMs);
  void slicePlaneShown();  // a hit: the 3D view shows the picked plane (DvrView::slice().plane())

 private:
  DvrView* dvr_;
  std::array<MprView*, 3> mpr_;
  ProfilePlot* profile_;
  const PickMethodChoice* choice_;
  std::shared_ptr<const OpenSeries> series_;
  StudyDocument* document_ = nullptr;
  std::optional<PickReport> lastPick_;
  render::ClickSpot lastClick_;
};

}  // namespace ui
