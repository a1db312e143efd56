// Shared helpers for the picking tests: scenes built from the analytic phantom model.
#pragma once
#include <cmath>
#include <vector>

#include "picking/pick.h"
#include "phantom/voxelize.h"

namespace picking_test {

// Scene over voxels that the caller keeps alive.
inline picking::Scene sceneOf(const phantom::Voxels& v, picking::TransferFunction tf, double stepMm = 0.5) {
  picking::Scene s;
  s.volume.voxels = v.type == core::VoxelType::Int16 ? static_cast<const void*>(v.int16Voxels.data())
                                                         : static_cast<const void*>(v.floatVoxels.data());
  s.volume.type = v.type;
  s.volume.grid = v.grid;
  s.tf = std::move(tf);
  s.sampleDistanceMm = stepMm;
  return s;
}

// A TF that is 0 below `edge - halfWidth`, `alpha` above `edge + halfWidth`.
inline picking::TransferFunction stepTf(double edge, double alpha, double halfWidth = 1.0) {
  picking::TransferFunction tf;
  tf.name = "step";
  tf.scalarOpacity.points = {{edge - halfWidth, 0.0}, {edge + halfWidth, alpha}};
  return tf;
}

// A cubic grid of n voxels per side centred on the LPS origin.
inline core::Grid cubeGrid(int n, double spacingMm, core::Mat3 direction = core::kIdentity3) {
  core::Grid g;
  g.dims = {n, n, n};
  g.spacingMm = {spacingMm, spacingMm, spacingMm};
  g.direction = direction;
  const double half = 0.5 * (n - 1);
  g.originLps = core::Vec3{} - core::mul(direction, {spacingMm * half, spacingMm * half, spacingMm * half});
  return g;
}

inline phantom::Voxels voxelize(const phantom::Phantom& p, const core::Grid& g,
                                core::VoxelType type = core::VoxelType::Int16, int supersample = 2) {
  phantom::VoxelizeOptions o;
  o.type = type;
  o.supersample = supersample;
  o.threads = 1;
  return phantom::voxelize(p, g, o);
}

// Rotation by angleDeg about a unit axis (Rodrigues), for oblique direction matrices.
inline core::Mat3 rotation(core::Vec3 axis, double angleDeg) {
  const core::Vec3 u = core::normalized(axis);
  const double a = angleDeg * std::acos(-1.0) / 180.0, c = std::cos(a), s = std::sin(a), t = 1 - c;
  return {t * u.x * u.x + c,       t * u.x * u.y - s * u.z, t * u.x * u.z + s * u.y,
          t * u.x * u.y + s * u.z, t * u.y * u.y + c,       t * u.y * u.z - s * u.x,
          t * u.x * u.z - s * u.y, t * u.y * u.z + s * u.x, t * u.z * u.z + c};
}

}  // namespace picking_test
