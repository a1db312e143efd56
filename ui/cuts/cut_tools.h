// Cutting away what hides the anatomy, and surfaces drawn with it, in the 3D view (issue 23;
// docs/ui.md, "Cuts and surfaces"): the crop box (vtkBoxWidget2's handles; a drag is one
// step), Clip in Front of the Slice (the volume between the viewer and the view-aligned slice
// is cut away, and the picked point gets a marker), scissors (a closed outline drawn on the
// 3D view, cutting away inside or outside it, along the view) and the Surfaces panel (File >
// Open Surface: STL, OBJ, PLY, VTP; opacity, colour, visibility, remove). Everything lives in
// the study's document (DocumentState::cuts) and reaches the one scene the renderer and the
// picker read; the segments' surfaces (SegmentTool::sceneSurfaces) join the opened ones
// there, so both are drawn from the scene's surfaces and picked from them. The main window
// only wires.
#pragma once
#include <QObject>
#include <QPointF>
#include <QString>
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <memory>
#include <vector>

#include "picking/scene.h"
#include "ui/cuts/cuts_state.h"

class QAction;
class vtkBoxRepresentation;
class QComboBox;
class QListWidget;
class QSlider;
class QTimer;
class QPushButton;
class QWidget;

namespace ui {

struct OpenSeries;
class DvrView;
class StudyDocument;

class CutTools : public QObject {
  Q_OBJECT
 public:
  CutTools(DvrView* dvr, QWidget* window);
  ~CutTools() override;

  void setSeries(std::shared_ptr<OpenSeries> series);
  void setDocument(StudyDocument* document);

  QWidget* panel() const { return panel_; }  // the Cuts and Surfaces dock's contents
  QAction* cropBoxAction() const { return cropAction_; }
  QAction* clipFrontAction() const { return clipFrontAction_; }
  QAction* scissorsAction() const { return scissorsAction_; }
  QAction* clearCutsAction() const { return clearAction_; }
  QAction* openSurfaceAction() const { return openSurfaceAction_; }

  // Scripted forms of the gestures (the GUI tests drive the mouse; these are what it does).
  // Scissors: the outline in logical pixels of the 3D view, cut with the panel's inside/outside.
  bool cutWithScissors(const std::vector<QPointF>& outlineLogicalPx, bool cutInside);
  // The crop box in continuous voxel indices, as one step (nullopt: no crop box).
  void setCropIndex(const std::optional<std::array<double, 6>>& box);
  // The view-aligned slice's plane as a clip plane, keeping what lies behind it; false (and a
  // message) when no slice is shown.
  bool clipInFrontOfSlice();
  // Moves of that slice along its normal (wheel, keys, Shift+drag in the 3D view) take the
  // clip plane and the marker with them; a run of moves is one step, ended once the slice has
  // rested kFollowRestMs.
  static constexpr int kFollowRestMs = 500;
  // File > Open Surface: a bad file opens surfaceErrorDialog and returns false.
  bool openSurface(const QString& path);
  void setSurfaceLook(int index, double opacity, std::array<double, 3> colour, bool visible);
  void removeSurface(int index);
  // The shown segments' surfaces on `series` (they follow the opened ones in the scene); ignored
  // while `series` is not this tool's (a series being switched to).
  void setSegmentSurfaces(const OpenSeries* series, std::vector<picking::Surface> surfaces);

  // The box widget's representation (tests read its handles' screen positions from it).
  vtkBoxRepresentation* cropRepresentation() const;

 signals:
  void sceneChanged();  // the series' scene has new cuts or surfaces: re-render, forget the pick
  void message(const QString& text, int timeoutMs);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void syncFromDocument();
  void followSlice(const core::Vec3& pointLps);
  void change(const std::function<void(CutsState&)>& edit, const QString& text);
  void applyToScene(const CutsState& cuts);
  void drawOpaqueOnTheCpuRayCaster(std::vector<picking::Surface>& surfaces);
  void placeBox(const std::array<double, 6>& index);
  std::array<double, 6> boxIndex() const;
  void onBoxInteraction(unsigned long event);
  void drawOutline();
  void finishOutline();
  void refreshSurfaceList();
  void selectedSurfaceEdited();
  std::shared_ptr<const picking::TriangleMesh> mesh(const std::string& path, QString* error);
  std::string frameOfReference() const;

  DvrView* dvr_;
  QWidget* window_;
  std::shared_ptr<OpenSeries> series_;
  StudyDocument* document_ = nullptr;
  QWidget* panel_ = nullptr;
  QAction* cropAction_ = nullptr;
  QAction* clipFrontAction_ = nullptr;
  QAction* scissorsAction_ = nullptr;
  QAction* clearAction_ = nullptr;
  QAction* openSurfaceAction_ = nullptr;
  QComboBox* scissorsMode_ = nullptr;
  QListWidget* surfaceList_ = nullptr;
  QSlider* opacitySlider_ = nullptr;
  QPushButton* colourButton_ = nullptr;
  QPushButton* removeButton_ = nullptr;
  bool syncing_ = false;
  QTimer* followRest_ = nullptr;  // ends the run of slice moves the clip plane follows
  std::optional<CutsState> applied_;  // what the scene holds now
  std::vector<QPointF> outline_;      // the scissors outline being drawn (logical px)
  bool drawing_ = false;
  std::map<std::string, std::shared_ptr<const picking::TriangleMesh>> meshes_;  // by path
  const OpenSeries* segmentSeries_ = nullptr;      // the series segmentSurfaces_ are on
  std::vector<picking::Surface> segmentSurfaces_;
  struct Vtk;
  std::unique_ptr<Vtk> vtk_;
};

}  // namespace ui
