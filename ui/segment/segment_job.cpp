#include "ui/segment/segment_job.h"

#include "render/surface_actor.h"
#include "segment/mesh.h"

namespace ui {
namespace {

void poll(const std::atomic<bool>* cancel) {
  if (cancel && cancel->load()) throw segment::Cancelled();
}

SegmentEdit grown(segment::GrowResult g, const core::VolumeView& values, const std::atomic<bool>* cancel) {
  SegmentEdit out;
  out.changed = g.voxels;
  out.estimate = g.estimate;
  if (g.voxels == 0) return out;
  poll(cancel);
  // The grow's own label map is the mask's: no round trip through the cropped mask.
  out.derived = deriveSegment(maskOf(g.labels, 1, g.box), g.labels, &values, true, [cancel] { return cancel && cancel->load(); });
  return out;
}

}  // namespace

SegmentDerived deriveSegment(std::shared_ptr<const SegmentMask> mask, const segment::LabelMap& map,
                             const core::VolumeView* values, bool prepare, const Cancelled& cancelled) {
  const auto check = [&cancelled] {
    if (cancelled && cancelled()) throw segment::Cancelled();
  };
  SegmentDerived d;
  d.mask = std::move(mask);
  if (d.mask->box.empty()) return d;
  segment::Mesh mesh = segment::labelSurface(map, 1, 0.5, &d.mask->box);
  check();
  if (values)
    d.quantities = segment::measure(map, 1, *values, &mesh, &d.mask->box);
  else
    d.quantities.voxels = d.mask->voxelCount();  // on another grid: no values to read
  check();
  auto surface = std::make_shared<picking::TriangleMesh>();
  surface->verticesLps = std::move(mesh.verticesLps);
  surface->triangles.assign(mesh.triangles.begin(), mesh.triangles.end());
  d.surface = std::move(surface);
  if (prepare) {
    picking::Surface s;
    s.mesh = d.surface;
    picking::prepareSurfaces({s});
    check();
    render::prepareSmoothSurface(d.surface);
  }
  return d;
}

SegmentEdit growJob(const picking::Scene& scene, const core::Vec3& seedLps, const std::atomic<bool>* cancel) {
  segment::GrowOptions options;
  options.tf = &scene.tf;
  options.cancel = cancel;
  return grown(segment::grow(scene.volume, seedLps, options), scene.volume, cancel);
}

SegmentEdit growFromPickJob(const picking::Scene& scene, const picking::Ray& ray, const picking::PickResult& pick,
                            const std::atomic<bool>* cancel) {
  segment::GrowOptions options;
  options.cancel = cancel;
  return grown(segment::growFromPick(scene, ray, pick, options), scene.volume, cancel);
}

SegmentEdit editJob(const SegmentMask& mask, const MaskEdit& edit, const core::VolumeView& values,
                    const std::atomic<bool>* cancel) {
  SegmentEdit out;
  segment::LabelMap map = labelMapOf(mask);
  segment::Box within = mask.box;
  poll(cancel);
  out.changed = edit(map, within);
  if (out.changed == 0) return out;
  poll(cancel);
  out.derived = deriveSegment(maskOf(map, 1, within), map, &values, true, [cancel] { return cancel && cancel->load(); });
  return out;
}

}  // namespace ui
