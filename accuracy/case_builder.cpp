#include "accuracy/case_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "accuracy/truth.h"

namespace accuracy {

PhantomVolume voxelizePhantom(phantom::Phantom model, const phantom::Grid& grid, double noiseSigma,
                              phantom::SampleType type) {
  phantom::VoxelizeOptions options;
  options.type = type;
  options.supersample = 2;
  options.noiseSigma = noiseSigma;
  options.seed = 2026;
  options.threads = 1;
  auto voxels = std::make_shared<const phantom::Voxels>(phantom::voxelize(model, grid, options));
  return {std::move(model), std::move(voxels)};
}

phantom::Grid centredGrid(std::array<int, 3> dims, picking::Vec3 spacingMm, picking::Mat3 direction) {
  phantom::Grid g;
  g.dims = dims;
  g.spacingMm = spacingMm;
  g.direction = direction;
  const picking::Vec3 half{spacingMm.x * 0.5 * (dims[0] - 1), spacingMm.y * 0.5 * (dims[1] - 1),
                           spacingMm.z * 0.5 * (dims[2] - 1)};
  g.originLps = picking::Vec3{} - picking::mul(direction, half);
  return g;
}

picking::Mat3 rotation(picking::Vec3 axis, double angleDeg) {
  const picking::Vec3 u = picking::normalized(axis);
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
  const bool int16 = voxels.type == phantom::SampleType::Int16;
  v.voxels = int16 ? static_cast<const void*>(voxels.int16Voxels.data())
                   : static_cast<const void*>(voxels.floatVoxels.data());
  v.type = int16 ? picking::VoxelType::Int16 : picking::VoxelType::Float32;
  v.dims = voxels.grid.dims;
  v.spacingMm = voxels.grid.spacingMm;
  v.originLps = voxels.grid.originLps;
  v.direction = voxels.grid.direction;
  return v;
}

picking::Scene defaultScene(const picking::VolumeView& volume, picking::TransferFunction tf) {
  picking::Scene scene;
  scene.volume = volume;
  scene.tf = std::move(tf);
  scene.sampleDistanceMm = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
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
  c.ray = {ray.originLps, picking::normalized(ray.direction)};
  c.designedStructure = std::move(designedStructure);
  const auto span = volumeSpan(c.scene.volume, c.ray);
  const auto truth = span ? dominantStructure(phantomSegments(volume.model, c.ray, *span), c.scene.tf) : std::nullopt;
  if (!truth) throw std::logic_error("study case '" + c.name + "': nothing visible along its ray");
  c.truth = *truth;
  c.toleranceMm = toleranceMm(c.truth, c.scene.volume);
  return c;
}

}  // namespace accuracy
