// The one scene description that feeds both the renderer (ui/) and the picker.
// Everything that changes what is visible lives here; the picker simulates exactly
// these effects and the renderer is configured from exactly these fields.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "picking/transfer_function.h"
#include "picking/vec3.h"

namespace picking {

enum class VoxelType { Int16, Float32 };

// A non-owning view of voxels, x fastest, then y, then z.
// world(i,j,k) = originLps + direction * (spacingMm .* (i,j,k)); the direction may be
// non-orthogonal (gantry tilt carried as a shear).
struct VolumeView {
  const void* voxels = nullptr;
  VoxelType type = VoxelType::Int16;
  std::array<int, 3> dims{0, 0, 0};
  Vec3 spacingMm{1, 1, 1};
  Vec3 originLps{0, 0, 0};
  Mat3 direction = kIdentity3;
};

enum class Interpolation { Nearest, Linear };
enum class BlendMode { Composite, MaximumIntensity };

// Keeps the half-space the normal points into: dot(p - pointLps, normal) >= 0.
struct ClipPlane {
  Vec3 pointLps;
  Vec3 normal;
};

struct Scene {
  VolumeView volume;
  TransferFunction tf;
  double sampleDistanceMm = 0.5;  // the renderer's fixed sample distance along the ray
  Interpolation interpolation = Interpolation::Linear;
  BlendMode blend = BlendMode::Composite;
  bool gradientOpacity = false;   // apply tf.gradientOpacity (only if the TF has one)
  // Cropping box in continuous voxel indices {imin, imax, jmin, jmax, kmin, kmax}.
  std::optional<std::array<double, 6>> croppingIndex;
  std::vector<ClipPlane> clipPlanes;
};

}  // namespace picking
