#include "ui/cuts/cut_tools.h"

#include <QAction>
#include <QColorDialog>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>

#include "meshio/mesh_file.h"
#include "picking/scissors_planes.h"
#include "render/crop_box_cut.h"
#include "render/scissors_shader.h"
#include "render/surface_actor.h"
#include "render/view_slice.h"
#include "ui/busy_cursor.h"
#include "ui/document/study_document.h"
#include "ui/loading/open_series.h"
#include "ui/views/dvr_view.h"

namespace ui {
namespace {

constexpr int kMaxOutlineVertices = 64;  // per scissors cut (the renderer takes 512 in all)

QString colourName(const std::array<double, 3>& c) {
  return QColor::fromRgbF(c[0], c[1], c[2]).name();
}

}  // namespace

struct CutTools::Vtk {
  vtkSmartPointer<vtkBoxWidget2> box = vtkSmartPointer<vtkBoxWidget2>::New();
  vtkSmartPointer<vtkBoxRepresentation> rep = vtkSmartPointer<vtkBoxRepresentation>::New();
  vtkSmartPointer<vtkCallbackCommand> boxCallback = vtkSmartPointer<vtkCallbackCommand>::New();
  bool boxPlaced = false, boxDragging = false;
  vtkSmartPointer<vtkActor> marker;            // the picked point, when clipping in front of the slice
  vtkSmartPointer<vtkActor2D> outline;         // the scissors outline while it is drawn
  vtkSmartPointer<vtkPolyData> outlineData = vtkSmartPointer<vtkPolyData>::New();
  std::vector<vtkSmartPointer<vtkActor>> surfaces;
  bool peeling = false;
};

CutTools::CutTools(DvrView* dvr, QWidget* window) : QObject(window), dvr_(dvr), window_(window), vtk_(std::make_unique<Vtk>()) {
  cropAction_ = new QAction("Crop Box", this);
  cropAction_->setCheckable(true);
  cropAction_->setToolTip("A box with handles in the 3D view: what lies outside it is cut away");
  clipFrontAction_ = new QAction("Clip in Front of the Slice", this);
  clipFrontAction_->setCheckable(true);
  clipFrontAction_->setToolTip("Cut away the volume between you and the slice through the last pick, and mark the picked point");
  scissorsAction_ = new QAction("Scissors", this);
  scissorsAction_->setCheckable(true);
  scissorsAction_->setToolTip("Draw a closed outline on the 3D view: the volume inside (or outside) it is cut away along the view");
  clearAction_ = new QAction("Clear Cuts", this);
  clearAction_->setToolTip("Remove the crop box, the clip plane and every scissors cut");
  openSurfaceAction_ = new QAction("Open Surface...", this);
  openSurfaceAction_->setToolTip("A mesh (STL, OBJ, PLY, VTP in LPS mm) drawn with the volume and picked through");

  connect(cropAction_, &QAction::triggered, this, [this](bool on) {
    if (syncing_ || !series_) return;
    if (on) {
      const auto& d = series_->data.volume->grid.dims;
      setCropIndex(std::array<double, 6>{0, double(d[0] - 1), 0, double(d[1] - 1), 0, double(d[2] - 1)});
    } else {
      setCropIndex(std::nullopt);
    }
  });
  followRest_ = new QTimer(this);
  followRest_->setSingleShot(true);
  followRest_->setInterval(kFollowRestMs);
  connect(followRest_, &QTimer::timeout, this, [this] {
    if (document_ && document_->inGesture()) document_->endGesture("Move the Clip Plane with the Slice");
  });
  connect(dvr_, &DvrView::sliceMoved, this, &CutTools::followSlice);
  connect(clipFrontAction_, &QAction::triggered, this, [this](bool on) {
    if (syncing_) return;
    if (on) {
      if (!clipInFrontOfSlice()) {
        const QSignalBlocker b(clipFrontAction_);
        clipFrontAction_->setChecked(false);
      }
    } else {
      change([](CutsState& c) { c.clipPlane.reset(); c.markerLps.reset(); }, "Remove Clip Plane");
    }
  });
  connect(scissorsAction_, &QAction::toggled, this, [this](bool on) {
    outline_.clear();
    drawing_ = false;
    drawOutline();
    if (on) emit message("Scissors: drag a closed outline on the 3D view (Escape cancels)", 6000);
  });
  connect(clearAction_, &QAction::triggered, this, [this] {
    change([](CutsState& c) { c.cropIndex.reset(); c.clipPlane.reset(); c.markerLps.reset(); c.scissors.clear(); }, "Clear Cuts");
  });
  connect(openSurfaceAction_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(window_, "Open Surface", QString(),
                                                      "Surfaces (*.stl *.obj *.ply *.vtp);;All files (*)");
    if (!path.isEmpty()) openSurface(path);
  });

  // The panel: cut tools, then the surfaces list.
  panel_ = new QWidget;
  auto* layout = new QVBoxLayout(panel_);
  const auto button = [](QAction* a) {
    auto* b = new QPushButton(a->text());
    b->setCheckable(a->isCheckable());
    b->setToolTip(a->toolTip());
    QObject::connect(b, &QPushButton::clicked, a, &QAction::trigger);
    QObject::connect(a, &QAction::toggled, b, &QPushButton::setChecked);
    return b;
  };
  layout->addWidget(button(cropAction_));
  layout->addWidget(button(clipFrontAction_));
  auto* scissorsRow = new QHBoxLayout;
  scissorsRow->addWidget(button(scissorsAction_));
  scissorsMode_ = new QComboBox;
  scissorsMode_->setObjectName("scissorsMode");
  scissorsMode_->addItems({"cut inside", "cut outside"});
  scissorsRow->addWidget(scissorsMode_);
  layout->addLayout(scissorsRow);
  layout->addWidget(button(clearAction_));
  layout->addWidget(new QLabel("Surfaces"));
  surfaceList_ = new QListWidget;
  surfaceList_->setObjectName("surfaceList");
  layout->addWidget(surfaceList_);
  auto* look = new QHBoxLayout;
  look->addWidget(new QLabel("Opacity"));
  opacitySlider_ = new QSlider(Qt::Horizontal);
  opacitySlider_->setObjectName("surfaceOpacity");
  opacitySlider_->setRange(0, 100);
  look->addWidget(opacitySlider_);
  colourButton_ = new QPushButton("Colour...");
  look->addWidget(colourButton_);
  layout->addLayout(look);
  auto* rows = new QHBoxLayout;
  auto* open = new QPushButton("Open...");
  connect(open, &QPushButton::clicked, openSurfaceAction_, &QAction::trigger);
  rows->addWidget(open);
  removeButton_ = new QPushButton("Remove");
  rows->addWidget(removeButton_);
  layout->addLayout(rows);
  layout->addStretch(1);
  connect(surfaceList_, &QListWidget::currentRowChanged, this, [this] { refreshSurfaceList(); });
  connect(surfaceList_, &QListWidget::itemChanged, this, [this] { selectedSurfaceEdited(); });
  connect(opacitySlider_, &QSlider::sliderReleased, this, [this] { selectedSurfaceEdited(); });
  connect(opacitySlider_, &QSlider::valueChanged, this, [this] {
    if (!opacitySlider_->isSliderDown()) selectedSurfaceEdited();
  });
  connect(colourButton_, &QPushButton::clicked, this, [this] {
    const int row = surfaceList_->currentRow();
    if (!document_ || row < 0 || row >= int(document_->state().cuts.surfaces.size())) return;
    const SurfaceItem s = document_->state().cuts.surfaces[size_t(row)];
    const QColor c = QColorDialog::getColor(QColor::fromRgbF(s.colour[0], s.colour[1], s.colour[2]), window_, "Surface Colour");
    if (c.isValid()) setSurfaceLook(row, s.opacity, {c.redF(), c.greenF(), c.blueF()}, s.visible);
  });
  connect(removeButton_, &QPushButton::clicked, this, [this] { removeSurface(surfaceList_->currentRow()); });

  // The crop box widget in the 3D view: faces and the centre move, no rotation or scaling
  // (the right button zooms the camera).
  vtk_->rep->SetPlaceFactor(1.0);
  vtk_->rep->GetOutlineProperty()->SetColor(render::kCropColour[0], render::kCropColour[1], render::kCropColour[2]);
  vtk_->rep->HandlesOn();
  vtk_->box->SetRepresentation(vtk_->rep);
  vtk_->box->SetInteractor(dvr_->vtkWidget()->renderWindow()->GetInteractor());
  vtk_->box->RotationEnabledOff();
  vtk_->box->ScalingEnabledOff();
  vtk_->boxCallback->SetClientData(this);
  vtk_->boxCallback->SetCallback([](vtkObject*, unsigned long event, void* self, void*) {
    static_cast<CutTools*>(self)->onBoxInteraction(event);
  });
  for (unsigned long e : {vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent, vtkCommand::EndInteractionEvent})
    vtk_->box->AddObserver(e, vtk_->boxCallback);

  // The scissors outline, drawn in display coordinates over the view.
  auto outlineMapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  outlineMapper->SetInputData(vtk_->outlineData);
  vtk_->outline = vtkSmartPointer<vtkActor2D>::New();
  vtk_->outline->SetMapper(outlineMapper);
  vtk_->outline->GetProperty()->SetColor(1.0, 0.3, 0.3);
  vtk_->outline->GetProperty()->SetLineWidth(2);
  vtk_->outline->SetVisibility(0);
  dvr_->renderer()->AddViewProp(vtk_->outline);

  // Installed after DvrView's own filter, so it sees the 3D view's events first.
  dvr_->vtkWidget()->installEventFilter(this);
}

CutTools::~CutTools() = default;

vtkBoxRepresentation* CutTools::cropRepresentation() const { return vtk_->rep; }

// VTK 9.1's CPU ray caster composites no translucent geometry inside its volume: with depth
// peeling it draws blocks of garbage, different each frame (and peels a large surface up to 16
// times a frame), without it the volume lands over the surface whatever the depth. It ends its
// rays at opaque geometry, as the picker ends them at an opaque surface: so there every surface
// is opaque, for renderer and picker alike (the study keeps its opacity), and one of opacity 0
// is not there at all.
void CutTools::drawOpaqueOnTheCpuRayCaster(std::vector<picking::Surface>& surfaces) {
  const size_t before = surfaces.size();
  surfaces.erase(std::remove_if(surfaces.begin(), surfaces.end(), [](const picking::Surface& s) { return !(s.opacity > 0); }),
                 surfaces.end());
  bool translucent = surfaces.size() != before;
  for (picking::Surface& s : surfaces) {
    translucent = translucent || s.opacity < 1;
    s.opacity = 1;
  }
  if (translucent)
    emit message("Translucent surfaces are drawn opaque by the CPU ray caster: choose Renderer GPU in the Rendering dock "
                 "to see through them (their opacity is kept in the study)",
                 10000);
}

void CutTools::setSeries(std::shared_ptr<OpenSeries> series) {
  series_ = std::move(series);
  applied_.reset();
  vtk_->boxPlaced = false;
  vtk_->box->SetEnabled(0);
  // setDocument follows and applies the document's cuts to this series.
}

void CutTools::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) connect(document_, &StudyDocument::changed, this, &CutTools::syncFromDocument);
  syncFromDocument();
}

std::string CutTools::frameOfReference() const {
  return series_ ? series_->data.volume->identity.frameOfReferenceUid : std::string();
}

void CutTools::change(const std::function<void(CutsState&)>& edit, const QString& text) {
  if (!document_ || !series_) return;
  DocumentState next = document_->state();
  next.cuts.frameOfReferenceUid = frameOfReference();
  edit(next.cuts);
  document_->change(next, text);
}

void CutTools::setCropIndex(const std::optional<std::array<double, 6>>& box) {
  change([&box](CutsState& c) { c.cropIndex = box; }, box ? "Crop Box" : "Remove Crop Box");
}

bool CutTools::clipInFrontOfSlice() {
  if (!series_ || !dvr_->slice().shown()) {
    emit message("Clip in Front of the Slice: click the 3D view first, so that a slice is shown", 6000);
    return false;
  }
  const core::Vec3 point = dvr_->slice().pointLps();
  core::Vec3 normal = dvr_->slice().normalLps();
  // Keep what lies behind the slice, seen from the camera: the normal points away from it.
  if (core::dot(normal, dvr_->viewDirection()) < 0) normal = -1.0 * normal;
  change([&](CutsState& c) {
    c.clipPlane = picking::ClipPlane{point, normal};
    c.markerLps = point;
  }, "Clip in Front of the Slice");
  return true;
}

void CutTools::followSlice(const core::Vec3& pointLps) {
  if (!document_ || !series_ || !document_->state().cuts.clipPlane) return;
  const picking::ClipPlane plane = *document_->state().cuts.clipPlane;
  // Only the plane made from this slice: one of another orientation (a later pick) stays.
  const core::Vec3 n = core::normalized(plane.normal);
  if (std::abs(core::dot(core::normalized(dvr_->slice().normalLps()), n)) < 1 - 1e-9) return;
  DocumentState next = document_->state();
  next.cuts.clipPlane->pointLps = pointLps;
  if (next.cuts.markerLps) *next.cuts.markerLps = *next.cuts.markerLps + core::dot(pointLps - plane.pointLps, n) * n;
  if (!document_->inGesture()) document_->beginGesture();
  document_->updateGesture(next);
  followRest_->start();
}

bool CutTools::cutWithScissors(const std::vector<QPointF>& outline, bool cutInside) {
  if (!series_ || outline.size() < 3) return false;
  if (document_ && int(document_->state().cuts.scissors.size()) >= render::kMaxScissorsCuts) {
    emit message(QString("At most %1 scissors cuts: clear the cuts first").arg(render::kMaxScissorsCuts), 6000);
    return false;
  }
  vtkCamera* camera = dvr_->renderer()->GetActiveCamera();
  double f[3], up[3], pos[3];
  camera->GetFocalPoint(f);
  camera->GetViewUp(up);
  camera->GetPosition(pos);
  const core::Vec3 focal{f[0], f[1], f[2]}, w = dvr_->viewDirection();
  core::Vec3 v{up[0], up[1], up[2]};
  v = core::normalized(v - core::dot(v, w) * w);
  picking::ScissorsCut cut;
  cut.originLps = focal;
  cut.uAxis = core::cross(v, w);  // u x v = w: the extrusion runs along the view
  cut.vAxis = v;
  if (!camera->GetParallelProjection()) cut.eyeLps = core::Vec3{pos[0], pos[1], pos[2]};
  cut.cutInside = cutInside;
  // Every outline point's ray meets the focal plane where the cut's projection puts it.
  const size_t stride = (outline.size() + kMaxOutlineVertices - 1) / kMaxOutlineVertices;
  for (size_t i = 0; i < outline.size(); i += stride) {
    picking::Ray ray;
    if (!dvr_->rayAt(outline[i], ray)) continue;
    const core::Vec3 d = core::normalized(ray.direction);
    const double t = core::dot(focal - ray.originLps, w) / core::dot(d, w);
    const core::Vec3 q = ray.originLps + t * d - focal;
    cut.polygonMm.push_back({core::dot(q, cut.uAxis), core::dot(q, cut.vAxis)});
  }
  if (cut.polygonMm.size() < 3) return false;
  change([&cut](CutsState& c) { c.scissors.push_back(cut); }, "Scissors");
  return true;
}

std::shared_ptr<const picking::TriangleMesh> CutTools::mesh(const std::string& path, QString* error) {
  auto it = meshes_.find(path);
  if (it != meshes_.end()) return it->second;
  try {
    auto m = std::make_shared<picking::TriangleMesh>(meshio::readMesh(path).mesh);
    meshes_[path] = m;
    return m;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return nullptr;
  }
}

bool CutTools::openSurface(const QString& path) {
  const BusyCursor busy;  // the mesh is read, and the scene drawn with it, on the GUI thread
  QString error;
  if (!series_ || !document_) error = "open a study before its surfaces";
  const std::string p = QFileInfo(path).absoluteFilePath().toStdString();
  meshes_.erase(p);  // opened again: read the file as it is now
  if (error.isEmpty() && !mesh(p, &error)) {
    if (error.isEmpty()) error = "the mesh could not be read";
  }
  if (!error.isEmpty()) {
    auto* box = new QMessageBox(QMessageBox::Critical, "Open Surface", "The surface could not be opened.",
                                QMessageBox::Ok, window_);
    box->setObjectName("surfaceErrorDialog");
    box->setInformativeText(error);
    box->setTextFormat(Qt::PlainText);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    emit message(error, 10000);
    return false;
  }
  SurfaceItem item;
  item.path = p;
  item.name = QFileInfo(path).fileName().toStdString();
  change([&item](CutsState& c) { c.surfaces.push_back(item); }, "Open Surface");
  return true;
}

void CutTools::setSurfaceLook(int index, double opacity, std::array<double, 3> colour, bool visible) {
  if (!document_ || index < 0 || index >= int(document_->state().cuts.surfaces.size())) return;
  change([&](CutsState& c) {
    SurfaceItem& s = c.surfaces[size_t(index)];
    s.opacity = std::clamp(opacity, 0.0, 1.0);
    s.colour = colour;
    s.visible = visible;
  }, "Surface Look");
}

void CutTools::setSegmentSurfaces(const OpenSeries* series, std::vector<picking::Surface> surfaces) {
  segmentSeries_ = series;
  segmentSurfaces_ = std::move(surfaces);
  if (!series_ || series != series_.get() || !applied_) return;  // syncFromDocument applies them
  applyToScene(*applied_);
  emit sceneChanged();
}

void CutTools::removeSurface(int index) {
  if (!document_ || index < 0 || index >= int(document_->state().cuts.surfaces.size())) return;
  change([index](CutsState& c) { c.surfaces.erase(c.surfaces.begin() + index); }, "Remove Surface");
}

void CutTools::selectedSurfaceEdited() {
  if (syncing_ || !document_) return;
  const int row = surfaceList_->currentRow();
  if (row < 0 || row >= int(document_->state().cuts.surfaces.size())) return;
  const SurfaceItem& s = document_->state().cuts.surfaces[size_t(row)];
  const bool visible = surfaceList_->item(row)->checkState() == Qt::Checked;
  setSurfaceLook(row, opacitySlider_->value() / 100.0, s.colour, visible);
}

void CutTools::refreshSurfaceList() {
  syncing_ = true;
  const std::vector<SurfaceItem> none;
  const std::vector<SurfaceItem>& items = document_ ? document_->state().cuts.surfaces : none;
  if (surfaceList_->count() != int(items.size())) {
    const int row = surfaceList_->currentRow();
    surfaceList_->clear();
    for (size_t i = 0; i < items.size(); ++i) surfaceList_->addItem(new QListWidgetItem);
    surfaceList_->setCurrentRow(items.empty() ? -1 : std::clamp(row < 0 ? int(items.size()) - 1 : row, 0, int(items.size()) - 1));
    if (!items.empty() && row >= int(items.size())) surfaceList_->setCurrentRow(int(items.size()) - 1);
  }
  for (size_t i = 0; i < items.size(); ++i) {
    QListWidgetItem* it = surfaceList_->item(int(i));
    it->setText(QString("%1  (%2%, %3)").arg(QString::fromStdString(items[i].name)).arg(std::lround(items[i].opacity * 100)).arg(colourName(items[i].colour)));
    it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
    it->setCheckState(items[i].visible ? Qt::Checked : Qt::Unchecked);
  }
  const int row = surfaceList_->currentRow();
  const bool selected = row >= 0 && row < int(items.size());
  opacitySlider_->setEnabled(selected);
  colourButton_->setEnabled(selected);
  removeButton_->setEnabled(selected);
  if (selected && !opacitySlider_->isSliderDown()) opacitySlider_->setValue(int(std::lround(items[size_t(row)].opacity * 100)));
  syncing_ = false;
}

void CutTools::syncFromDocument() {
  CutsState cuts;
  if (document_ && series_) {
    const CutsState& s = document_->state().cuts;
    // Cuts placed in another Frame of Reference do not apply to this series.
    if (s.frameOfReferenceUid.empty() || s.frameOfReferenceUid == frameOfReference()) cuts = s;
    else cuts.surfaces = {};
  }
  syncing_ = true;
  cropAction_->setChecked(cuts.cropIndex.has_value());
  clipFrontAction_->setChecked(cuts.clipPlane.has_value());
  syncing_ = false;
  refreshSurfaceList();
  if (!series_) return;
  if (!applied_ || *applied_ != cuts) {
    applyToScene(cuts);
    applied_ = cuts;
    emit sceneChanged();
  }
}

void CutTools::applyToScene(const CutsState& cuts) {
  picking::Scene& scene = series_->scene;
  scene.croppingIndex = cuts.cropIndex;
  scene.clipPlanes.clear();
  if (cuts.clipPlane) scene.clipPlanes.push_back(*cuts.clipPlane);
  scene.scissors = cuts.scissors;
  if (scene.renderer == picking::Renderer::Cpu && !scene.scissors.empty()) {
    // The per-sample scissors test is a GPU ray caster shader (render/scissors_shader). The CPU
    // ray caster clips by planes, as the picker does: cuts of the outside of a convex outline
    // are exactly such planes. Any other cut it cannot draw, so then neither renderer nor
    // picker cuts at all: see = pick holds.
    std::vector<picking::ClipPlane> planes;
    bool all = true;
    for (const picking::ScissorsCut& cut : scene.scissors) {
      const auto kept = picking::keptByClipPlanes(cut);
      if (!kept) all = false;
      else planes.insert(planes.end(), kept->begin(), kept->end());
    }
    scene.scissors.clear();
    if (all) {
      scene.clipPlanes.insert(scene.clipPlanes.end(), planes.begin(), planes.end());
    } else {
      emit message("Scissors cutting inside, or along an outline that is not convex, are drawn by the GPU ray caster "
                   "only: choose Renderer GPU in the Rendering dock to apply them (they are kept in the study)", 10000);
    }
  }
  scene.surfaces.clear();
  vtkRenderer* renderer = dvr_->renderer();
  for (auto& a : vtk_->surfaces) renderer->RemoveViewProp(a);
  vtk_->surfaces.clear();
  for (const SurfaceItem& item : cuts.surfaces) {
    if (!item.visible) continue;
    QString error;
    auto m = mesh(item.path, &error);
    if (!m) {
      emit message("Surface " + QString::fromStdString(item.name) + ": " + error, 10000);
      continue;
    }
    picking::Surface s;
    s.mesh = m;
    s.opacity = item.opacity;
    s.colour = item.colour;
    s.name = item.name;
    scene.surfaces.push_back(s);
  }
  const size_t opened = scene.surfaces.size();
  if (segmentSeries_ == series_.get())
    scene.surfaces.insert(scene.surfaces.end(), segmentSurfaces_.begin(), segmentSurfaces_.end());
  if (scene.renderer == picking::Renderer::Cpu) drawOpaqueOnTheCpuRayCaster(scene.surfaces);
  // Drawn from the scene's surfaces, as the picker reads them.
  for (size_t i = 0; i < scene.surfaces.size(); ++i) {
    render::SurfaceLook look;
    look.smooth = i >= opened;  // a segment's voxel-made surface
    auto actor = render::makeSurfaceActor(scene.surfaces[i], look);
    renderer->AddViewProp(actor);
    vtk_->surfaces.push_back(actor);
  }
  // Translucent surfaces inside the ray-cast volume need depth peeling to composite in depth
  // order, as the picker does (docs/wysiwyp-consistency.md, "Surfaces").
  if (!scene.surfaces.empty() && !vtk_->peeling) {
    render::enableTranslucentSurfacesInVolume(renderer);
    vtk_->peeling = true;
  }
  // The crop box widget follows the document unless it is being dragged.
  if (cuts.cropIndex) {
    if (!vtk_->boxDragging) placeBox(*cuts.cropIndex);
    vtk_->box->SetEnabled(1);
  } else {
    vtk_->box->SetEnabled(0);
  }
  // The picked point's marker.
  if (vtk_->marker) renderer->RemoveViewProp(vtk_->marker);
  vtk_->marker = nullptr;
  if (cuts.markerLps) {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetCenter(cuts.markerLps->x, cuts.markerLps->y, cuts.markerLps->z);
    sphere->SetRadius(std::max(1.5, 2.0 * series_->minSpacingMm));
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtk_->marker = vtkSmartPointer<vtkActor>::New();
    vtk_->marker->SetMapper(mapper);
    vtk_->marker->GetProperty()->SetColor(1.0, 0.2, 0.9);
    renderer->AddViewProp(vtk_->marker);
  }
}

// ---- the crop box ------------------------------------------------------------------------

void CutTools::placeBox(const std::array<double, 6>& index) {
  const core::Grid& g = series_->data.volume->grid;
  if (!vtk_->boxPlaced) {
    // Placed once on the whole volume in model coordinates; the transform below moves it.
    double bounds[6] = {0, (g.dims[0] - 1) * g.spacingMm[0], 0, (g.dims[1] - 1) * g.spacingMm[1], 0,
                        (g.dims[2] - 1) * g.spacingMm[2]};
    vtk_->rep->PlaceWidget(bounds);
    vtk_->boxPlaced = true;
  }
  // model -> LPS, after the placed box is scaled and moved onto the crop (in model mm).
  auto scale = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int a = 0; a < 3; ++a) {
    const double n = std::max(1.0, double(g.dims[size_t(a)] - 1));
    scale->SetElement(a, a, (index[size_t(2 * a + 1)] - index[size_t(2 * a)]) / n);
    scale->SetElement(a, 3, index[size_t(2 * a)] * g.spacingMm[size_t(a)]);
  }
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  vtkMatrix4x4::Multiply4x4(series_->data.modelToLps, scale, m);
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->SetMatrix(m);
  vtk_->rep->SetTransform(t);
}

std::array<double, 6> CutTools::boxIndex() const {
  const core::Grid& g = series_->data.volume->grid;
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtk_->rep->GetPolyData(pd);
  auto inv = vtkSmartPointer<vtkMatrix4x4>::New();
  vtkMatrix4x4::Invert(series_->data.modelToLps, inv);
  std::array<double, 6> box{1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  for (vtkIdType i = 0; i < 8 && i < pd->GetNumberOfPoints(); ++i) {
    double p[4] = {0, 0, 0, 1}, q[4];
    pd->GetPoint(i, p);
    p[3] = 1;
    inv->MultiplyPoint(p, q);
    for (int a = 0; a < 3; ++a) {
      const double idx = q[a] / g.spacingMm[size_t(a)];
      box[size_t(2 * a)] = std::min(box[size_t(2 * a)], idx);
      box[size_t(2 * a + 1)] = std::max(box[size_t(2 * a + 1)], idx);
    }
  }
  for (int a = 0; a < 3; ++a) {
    const double hi = g.dims[size_t(a)] - 1;
    box[size_t(2 * a)] = std::clamp(box[size_t(2 * a)], 0.0, hi);
    box[size_t(2 * a + 1)] = std::clamp(box[size_t(2 * a + 1)], box[size_t(2 * a)], hi);
  }
  return box;
}

void CutTools::onBoxInteraction(unsigned long event) {
  if (!document_ || !series_) return;
  if (event == vtkCommand::StartInteractionEvent) {
    vtk_->boxDragging = true;
    document_->beginGesture();
    return;
  }
  DocumentState next = document_->state();
  next.cuts.frameOfReferenceUid = frameOfReference();
  next.cuts.cropIndex = boxIndex();
  if (event == vtkCommand::InteractionEvent) {
    if (document_->inGesture()) document_->updateGesture(next);
    return;
  }
  vtk_->boxDragging = false;
  if (document_->inGesture()) {
    document_->updateGesture(next);
    document_->endGesture("Crop Box");
  }
  placeBox(*document_->state().cuts.cropIndex);  // the clamped box
  dvr_->render();
}

// ---- scissors ----------------------------------------------------------------------------

void CutTools::drawOutline() {
  const double dpr = dvr_->vtkWidget()->devicePixelRatioF();
  const double heightPx = dvr_->vtkWidget()->height() * dpr;
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const QPointF& p : outline_) points->InsertNextPoint(p.x() * dpr, heightPx - p.y() * dpr, 0);
  if (outline_.size() >= 2) {
    lines->InsertNextCell(vtkIdType(outline_.size() + 1));
    for (vtkIdType i = 0; i < vtkIdType(outline_.size()); ++i) lines->InsertCellPoint(i);
    lines->InsertCellPoint(0);
  }
  vtk_->outlineData->SetPoints(points);
  vtk_->outlineData->SetLines(lines);
  vtk_->outlineData->Modified();
  vtk_->outline->SetVisibility(outline_.size() >= 2 ? 1 : 0);
  dvr_->vtkWidget()->renderWindow()->Render();
}

void CutTools::finishOutline() {
  const std::vector<QPointF> outline = std::move(outline_);
  outline_.clear();
  drawing_ = false;
  drawOutline();
  scissorsAction_->setChecked(false);
  if (!cutWithScissors(outline, scissorsMode_->currentIndex() == 0))
    emit message("Scissors: the outline needs at least three points inside the view", 6000);
}

bool CutTools::eventFilter(QObject* watched, QEvent* event) {
  if (watched != dvr_->vtkWidget() || !scissorsAction_->isChecked()) return QObject::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* m = static_cast<QMouseEvent*>(event);
      if (m->button() != Qt::LeftButton) return false;
      drawing_ = true;
      outline_ = {m->localPos()};
      return true;
    }
    case QEvent::MouseMove: {
      if (!drawing_) return false;
      const QPointF p = static_cast<QMouseEvent*>(event)->localPos();
      if ((p - outline_.back()).manhattanLength() >= 3) {
        outline_.push_back(p);
        drawOutline();
      }
      return true;
    }
    case QEvent::MouseButtonRelease: {
      auto* m = static_cast<QMouseEvent*>(event);
      if (m->button() != Qt::LeftButton || !drawing_) return false;
      finishOutline();
      return true;
    }
    case QEvent::MouseButtonDblClick:
      return true;
    case QEvent::KeyPress:
      if (static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        scissorsAction_->setChecked(false);
        return true;
      }
      return false;
    default:
      return false;
  }
}

}  // namespace ui
