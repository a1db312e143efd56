// A loaded 3D volume in patient coordinates (DICOM LPS, mm). No Qt, no VTK.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/grid.h"
#include "core/rescale.h"
#include "core/volume_view.h"
#include "core/voxel_type.h"
#include "io/study_identity.h"
#include "io/voxel_allocator.h"

namespace io {

using core::VoxelType;

// value = voxel * slope + intercept for the whole volume (core/rescale.h).
using core::Rescale;

// Voxels x fastest, then y, then z. Int16 voxels hold the stored integers (unsigned 16-bit
// ones offset by -32768, which the intercept takes back) and `rescale` maps them to values;
// float voxels (frames with rescales no single one covers, 32-bit or float data) hold the values.
struct Volume {
  core::Grid grid;
  VoxelType type = VoxelType::Int16;
  Rescale rescale;
  VoxelVector<int16_t> int16Voxels;  // used when type == Int16
  VoxelVector<float> floatVoxels;    // used when type == Float32
  std::string seriesUid, description, modality;
  std::vector<std::string> warnings;
  // One DICOM file of the series (empty for NRRD and other volume files): where a DICOM SR
  // about this volume takes its patient, study and Frame of Reference.
  std::string sourceFile;
  // Every DICOM file of the series, in slice order (empty for volume files): what a
  // measurement report's image references are looked up in (pacs/sr_reader.h).
  std::vector<std::string> sourceFiles = {};
  StudyIdentity identity = {};  // whose images: patient, study, series number, Frame of Reference
  // Slices were filled in by interpolation (uneven gaps resampled onto a regular grid): the
  // panes say so, since such a slice is not one the scanner made.
  bool interpolatedSlices = false;

  const void* data() const {
    return type == VoxelType::Int16 ? static_cast<const void*>(int16Voxels.data())
                                    : static_cast<const void*>(floatVoxels.data());
  }
  // The voxels as picking and reformat read them (no copy; valid while this volume lives).
  core::VolumeView view() const { return {data(), type, rescale, grid}; }
  double valueAt(int64_t index) const {
    return type == VoxelType::Int16 ? rescale.value(int16Voxels[size_t(index)]) : floatVoxels[size_t(index)];
  }
  int64_t voxelCount() const { return grid.voxelCount(); }
};

}  // namespace io
