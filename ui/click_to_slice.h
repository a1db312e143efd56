// Click-to-slice (docs/ui.md): a click in the 3D view casts the pixel's ray, picks with the
// chosen method on the open series' scene, and on a hit shows a view-aligned slice through
// the point in the 3D view and moves every MPR crosshair there. A second click on the same
// spot (render/click_spot.h), or any click while the volume is hidden, hides or shows the
// volume instead. Keeps the last pick (for the same-spot test and tests) and the session's
// picks (File > Export Picks).
#pragma once
#include <QObject>
#include <QPointF>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/click_spot.h"
#include "markups/markups.h"
#include "ui/pick_report.h"

namespace ui {

class DvrView;
class MprView;
class PickMethodChoice;
class ProfilePlot;
struct OpenSeries;

class ClickToSlice : public QObject {
  Q_OBJECT
 public:
  ClickToSlice(DvrView* dvr, std::array<MprView*, 3> mpr, ProfilePlot* profile, const PickMethodChoice* choice,
               QObject* parent);

  void setSeries(std::shared_ptr<const OpenSeries> series);  // forgets the last pick
  void click(const QPointF& logicalPos);
  // After a change of scene or method: the same click may now pick something else.
  void forgetLastPick() { lastPick_.reset(); }

  const std::optional<PickReport>& lastPick() const { return lastPick_; }
  const std::vector<markups::Point>& picks() const { return picks_; }
  // How each of picks() was made, one per pick, as the DICOM SR records it (method
  // "wysiwyp", "first-hit", ...; position "front" or "centre"); picks opened from a markups
  // file are "imported" / "file".
  struct PickHow {
    std::string method, position;
  };
  const std::vector<PickHow>& picksHow() const { return picksHow_; }
  void clearPicks() {
    picks_.clear();
    picksHow_.clear();
  }
  void addPicks(const std::vector<markups::Point>& points) {
    picks_.insert(picks_.end(), points.begin(), points.end());
    picksHow_.resize(picks_.size(), PickHow{"imported", "file"});
  }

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
  std::optional<PickReport> lastPick_;
  render::ClickSpot lastClick_;
  std::vector<markups::Point> picks_;
  std::vector<PickHow> picksHow_;
};

}  // namespace ui
