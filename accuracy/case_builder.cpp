#include "accuracy/case_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "accuracy/truth.h"

namespace accuracy {

PhantomVolume voxelizePhantom(phantom::Phantom model, const core::Grid& grid, double noiseSigma,
                              core::VoxelType type) {
  phantom::VoxelizeOptions options;
  options.type = type;
  options.supersample = 2;
  options.noiseSigma = noiseSigma;
  options.seed = 2026;
  options.threads = 1;
  auto voxels = std::make_shared<const phantom::Voxels>(phantom::voxelize(model, grid, options));
  return {std::move(model), std::move(voxels)};
}

core::Grid centredGrid(std::array<int, 3> dims, core::Vec3 spacingMm, core::Mat3 direction) {
  core::Grid g;
  g.dims = {dims[0], dims[1], dims[2]};
  g.spacingMm = spacingMm;
  g.direction = direction;
  const core::Vec3 half{spacingMm.x * 0.5 * (dims[0] - 1), spacingMm.y * 0.5 * (dims[1] - 1),
                           spacingMm.z * 0.5 * (dims[2] - 1)};
  g.originLps = core::Vec3{} - core::mul(direction, half);
  return g;
}

core::Mat3 rotation(core::Vec3 axis, double angleDeg) {
  const core::Vec3 u = core::normalized(axis);
  const double a = angleDeg * std::acos(-1.0) / 180.0, c = std::cos(a), s = std::sin(a), t = 1 - c;
  return {t * u.x * u.x + c,       t * u.x * u.y - s * u.z, t * u.x * u.z + s * u.y,
          t * u.x * u.y + s * u.z, t * u.y * u.y + c,       t * u.y * u.z - s * u.x,
          t * u.x * u.z - s * u.y, t * u.y * u.z + s * u.x, t * u.z * u.z + c};
}

picking::TransferFunction opacityTf(std::string name, std::vector<std::array<double, 2>> points) {
  picking::TransferFunction tf;
  tf.name = std::move(name);
  tf.scalarOpacity.points = std::move(points);
  tf.opacityUnitDistanceMm = 1.0;
  return tf;
}

picking::VolumeView viewOf(const phantom::Voxels& voxels) {
  picking::VolumeView v;
  const bool int16 = voxels.type == core::VoxelType::Int16;
  v.voxels = int16 ? static_cast<const void*>(voxels.int16Voxels.data())
                   : static_cast<const void*>(voxels.floatVoxels.data());
  v.type = voxels.type;
  v.grid = voxels.grid;
  return v;
}

picking::Scene defaultScene(const picking::VolumeView& volume, picking::TransferFunction tf) {
  picking::Scene scene;
  scene.volume = volume;
  scene.tf = std::move(tf);
  scene.sampleDistanceMm = std::min({volume.grid.spacingMm.x, volume.grid.spacingMm.y, volume.grid.spacingMm.z});
  return scene;
}

StudyCase phantomCase(std::string name, std::string category, std::string description, const PhantomVolume& volume,
                      picking::TransferFunction tf, picking::Ray ray, std::string designedStructure) {
  StudyCase c;
  c.name = std::move(name);
  c.category = std::move(category);
  c.description = std::move(description);
  c.voxelOwner = volume.voxels;
  c.scene = defaultScene(viewOf(*volume.voxels), std::move(tf));
  c.ray = {ray.originLps, core::normalized(ray.direction)};
  c.designedStructure = std::move(designedStructure);
  const auto span = volumeSpan(c.scene.volume, c.ray);
  const auto truth = span ? dominantStructure(phantomSegments(volume.model, c.ray, *span), c.scene.tf) : std::nullopt;
  if (!truth) throw std::logic_error("study case '" + c.name + "': nothing visible along its ray");
  c.truth = *truth;
  c.toleranceMm = toleranceMm(c.truth, c.scene.volume);
  return c;
}

}  // namespace accuracy
