// The crop box in the MPR panes (docs/ui.md, "Cuts and surfaces"): where each pane's plane
// cuts the document's crop box is drawn over the pane (render/crop_box_overlay), and its
// outline is a handle: a left press within kGrabPx of a corner grabs the two faces meeting
// there, of an edge the face it lies on; the drag moves those faces to the point under the
// cursor (along their voxel axes, render::movedFaces) and is one undoable step of the
// study's document ("Crop Box"), so the renderer and the picker follow through the one
// scene (ui/cuts/cut_tools applies it). As ui/measure/measure_editing, an event filter on
// each pane installed after the others', taking only presses that start on the outline.
#pragma once
#include <QObject>
#include <QPoint>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "render/crop_box_cut.h"

namespace render {
class CropBoxOverlay;
}

namespace ui {

class MprView;
class StudyDocument;
struct OpenSeries;

class CropBoxPanes : public QObject {
  Q_OBJECT
 public:
  // panes: the axial, coronal, sagittal and picked-plane panes.
  CropBoxPanes(std::array<MprView*, 4> panes, QObject* parent);
  ~CropBoxPanes() override;

  void setSeries(std::shared_ptr<const OpenSeries> series);
  void setDocument(StudyDocument* document);

  // What pane p draws now (empty: no crop box, or its plane misses it).
  const render::CropBoxCut& cutIn(int pane) const { return cuts_[size_t(pane)]; }
  // The faces a press at widgetPos in pane p would grab (none: the pane's own press).
  std::vector<int> facesAt(int pane, const QPoint& widgetPos) const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  std::optional<std::array<double, 6>> box() const;  // the document's, when on this series
  void redraw(size_t pane);
  void redrawAll();
  void drag(const QPoint& widgetPos);

  std::array<MprView*, 4> panes_;
  std::array<std::unique_ptr<render::CropBoxOverlay>, 4> overlays_;
  std::array<render::CropBoxCut, 4> cuts_;
  std::optional<std::array<double, 6>> drawnBox_;  // the box the cuts were made of
  std::shared_ptr<const OpenSeries> series_;
  StudyDocument* document_ = nullptr;
  int dragPane_ = -1;
  std::vector<int> dragFaces_;
};

}  // namespace ui
