// Helpers the case families share: voxelizing a phantom once for several rays, scenes at
// the workstation's default sample distance, and the truth for each ray.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "phantom/voxelize.h"
#include "accuracy/study_case.h"

namespace accuracy {

// A voxelized phantom shared by the cases that look at it.
struct PhantomVolume {
  phantom::Phantom model;
  std::shared_ptr<const phantom::Voxels> voxels;
};

// Voxelizes on one thread (the study runs inside tests, also under ASan) with 2x2x2
// supersampled edges (partial volume) and optional Gaussian noise (sigma in value units).
PhantomVolume voxelizePhantom(phantom::Phantom model, const core::Grid& grid, double noiseSigma = 0,
                              core::VoxelType type = core::VoxelType::Int16);

// A grid of dims voxels of spacingMm centred on the LPS origin, with an optional rotation.
core::Grid centredGrid(std::array<int, 3> dims, core::Vec3 spacingMm,
                          core::Mat3 direction = core::kIdentity3);
// Rotation by angleDeg about an axis (Rodrigues), for oblique volumes.
core::Mat3 rotation(core::Vec3 axis, double angleDeg);

// Opacity points (value, opacity) with a 1 mm unit distance.
picking::TransferFunction opacityTf(std::string name, std::vector<std::array<double, 2>> points);

// The workstation's default scene for these voxels: sample distance = smallest spacing
// (render::Quality::Normal), linear interpolation, composite blending.
picking::Scene defaultScene(const picking::VolumeView& volume, picking::TransferFunction tf);
picking::VolumeView viewOf(const phantom::Voxels& voxels);

// A case on a phantom: the ray is normalised and its truth computed from the exact model.
// Throws std::logic_error when nothing along the ray is visible (a broken case).
StudyCase phantomCase(std::string name, std::string category, std::string description, const PhantomVolume& volume,
                      picking::TransferFunction tf, picking::Ray ray, std::string designedStructure);

}  // namespace accuracy
