// What a segment edit computes on the segment tool's worker thread (issue 24: nothing over
// 100 ms on the GUI thread that could run on a worker): the grown or edited mask and what is
// derived from it, its quantities and its surface, with the surface's pick hierarchy and its
// polydata for the 3D view (vertex normals included) built there too. A job reads only what it was handed (immutable masks and voxels, a copy of the
// scene), never the tool, the series' live scene or the document; the GUI thread commits
// the result.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>

#include "core/volume_view.h"
#include "picking/pick.h"
#include "picking/scene.h"
#include "picking/surface.h"
#include "segment/grow.h"
#include "segment/label_map.h"
#include "segment/measure.h"
#include "ui/segment/segment_state.h"

namespace ui {

// The quantities and the 3D surface of a mask, as of that mask.
struct SegmentDerived {
  std::shared_ptr<const SegmentMask> mask;  // what it was computed for
  segment::Quantities quantities;
  std::shared_ptr<const picking::TriangleMesh> surface;  // null: no voxel
};

// Polled between the steps (and inside the grow): true stops the job with segment::Cancelled.
using Cancelled = std::function<bool()>;

// map: the mask as a label map (label 1). values: the series' voxels when the mask lies on
// their grid (null: only the voxel count). prepare: build the surface's pick hierarchy and its
// smooth polydata now (picking::prepareSurfaces, render::prepareSmoothSurface: each kept while
// the surface lives), as a worker does.
SegmentDerived deriveSegment(std::shared_ptr<const SegmentMask> mask, const segment::LabelMap& map,
                             const core::VolumeView* values, bool prepare, const Cancelled& cancelled = {});

struct SegmentEdit {
  SegmentDerived derived;      // derived.mask: the new mask
  int64_t changed = 0;         // voxels grown, or changed by the edit
  segment::RangeEstimate estimate;  // a grow's range
};

// A grow from a seed (LPS mm) or from a WYSIWYP pick, on the scene's volume with its TF.
SegmentEdit growJob(const picking::Scene& scene, const core::Vec3& seedLps, const std::atomic<bool>* cancel);
SegmentEdit growFromPickJob(const picking::Scene& scene, const picking::Ray& ray, const picking::PickResult& pick,
                            const std::atomic<bool>* cancel);
// An edit of a mask on the series' grid: edit(map, within) changes the label map (label 1)
// and widens `within` to a box holding every voxel after it; it returns the voxels changed.
using MaskEdit = std::function<int64_t(segment::LabelMap&, segment::Box&)>;
SegmentEdit editJob(const SegmentMask& mask, const MaskEdit& edit, const core::VolumeView& values,
                    const std::atomic<bool>* cancel);

}  // namespace ui
