// The ray-profile plot (as the paper's figures 11 and 12): accumulated opacity A(s) and its
// derivatives along the picked ray, the candidate intervals, the chosen one, and where each
// method would pick. Plain QPainter; no data, no plot.
#pragma once
#include <QString>
#include <QWidget>
#include <vector>

#include "picking/pick.h"

namespace ui {

struct ProfileMarker {
  QString method;   // e.g. "first-hit"
  bool hit = false;
  double sMm = 0;   // ray parameter of that method's pick
};

class ProfilePlot : public QWidget {
  Q_OBJECT
 public:
  explicit ProfilePlot(QWidget* parent = nullptr);
  // entryMm: the ray parameter where the ray enters the volume; depths are shown from there,
  // as the status bar's pick summary gives them.
  void setProfile(const picking::Profile& profile, const std::vector<ProfileMarker>& markers, double entryMm);
  void clear();
  bool hasProfile() const { return !profile_.s.empty(); }
  QSize sizeHint() const override { return {420, 220}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  picking::Profile profile_;
  std::vector<ProfileMarker> markers_;
  double viewS0_ = 0, viewS1_ = 1;  // the depth range shown: where A rises, and every marker
  double entryMm_ = 0;
};

}  // namespace ui
