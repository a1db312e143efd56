#include "ui/segment/segment_overlay.h"

#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkImageProperty.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

#include "render/overlay_layer.h"
#include "ui/views/mpr_view.h"

namespace ui {

namespace {
constexpr uint8_t kFillAlpha = 110;      // translucent: the grey values stay readable
constexpr uint8_t kSelectedAlpha = 150;  // the selected segment a little stronger
}  // namespace

SegmentSliceOverlay::SegmentSliceOverlay(MprView* pane)
    : pane_(pane),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      image_(vtkSmartPointer<vtkImageData>::New()),
      actor_(vtkSmartPointer<vtkImageActor>::New()) {
  actor_->GetMapper()->SetInputData(image_);
  actor_->GetProperty()->SetInterpolationTypeToNearest();
  actor_->VisibilityOff();
  renderer_->AddViewProp(actor_);
  render::stackOverPane(renderer_, pane->renderer());
}

SegmentSliceOverlay::~SegmentSliceOverlay() {
  render::unstackFromPane(renderer_);
}

void SegmentSliceOverlay::show(const std::vector<const Segment*>& segments, int selectedId) {
  filled_ = 0;
  vtkImageData* slice = segments.empty() || !pane_->hasVolume() ? nullptr : pane_->sliceImage();
  if (!slice) {
    actor_->VisibilityOff();
    return;
  }
  int extent[6];
  double origin[3], spacing[3];
  slice->GetExtent(extent);
  slice->GetOrigin(origin);
  slice->GetSpacing(spacing);
  const int nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1;
  image_->SetExtent(extent[0], extent[1], extent[2], extent[3], 0, 0);
  image_->SetOrigin(origin[0], origin[1], 0);
  image_->SetSpacing(spacing[0], spacing[1], 1);
  image_->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* rgba = static_cast<uint8_t*>(image_->GetScalarPointer());
  std::fill(rgba, rgba + size_t(nx) * size_t(ny) * 4, uint8_t(0));
  vtkMatrix4x4* toLps = pane_->sliceToLps();
  const auto planeToLps = [toLps](double u, double v) {
    const double in[4] = {u, v, 0, 1};
    double out[4];
    toLps->MultiplyPoint(in, out);
    return core::Vec3{out[0], out[1], out[2]};
  };
  for (const Segment* s : segments) {
    const SegmentMask& m = *s->mask;
    if (m.box.empty()) continue;
    // Pixel (a, b) -> continuous index: affine, so one start and two steps.
    const double u0 = origin[0] + extent[0] * spacing[0], v0 = origin[1] + extent[2] * spacing[1];
    const core::Vec3 i00 = m.grid.lpsToIndex(planeToLps(u0, v0));
    const core::Vec3 da = m.grid.lpsToIndex(planeToLps(u0 + spacing[0], v0)) - i00;
    const core::Vec3 db = m.grid.lpsToIndex(planeToLps(u0, v0 + spacing[1])) - i00;
    const uint8_t alpha = s->id == selectedId ? kSelectedAlpha : kFillAlpha;
    for (int b = 0; b < ny; ++b) {
      const core::Vec3 row = i00 + double(b) * db;
      for (int a = 0; a < nx; ++a) {
        const core::Vec3 ijk = row + double(a) * da;
        const int64_t i = int64_t(std::floor(ijk.x + 0.5)), j = int64_t(std::floor(ijk.y + 0.5)),
                      k = int64_t(std::floor(ijk.z + 0.5));
        if (!m.at(i, j, k)) continue;
        uint8_t* px = rgba + 4 * (size_t(b) * size_t(nx) + size_t(a));
        if (px[3] == 0) ++filled_;
        px[0] = s->colour[0];
        px[1] = s->colour[1];
        px[2] = s->colour[2];
        px[3] = alpha;
      }
    }
  }
  image_->Modified();
  actor_->SetUserMatrix(toLps);
  actor_->SetVisibility(filled_ > 0);
}

}  // namespace ui
