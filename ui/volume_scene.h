// Adapts io's loaded volume to picking's non-owning view (no copy). Header-only and free
// of Qt/VTK so that sightline-cli can use it without the GUI libraries.
#pragma once
#include "io/volume.h"
#include "picking/scene.h"

namespace ui {

inline picking::VolumeView volumeView(const io::Volume& v) {
  picking::VolumeView view;
  view.voxels = v.data();
  view.type = v.type == io::VoxelType::Int16 ? picking::VoxelType::Int16 : picking::VoxelType::Float32;
  for (int a = 0; a < 3; ++a) {
    view.dims[a] = static_cast<int>(v.geometry.dims[a]);
    view.spacingMm[a] = v.geometry.spacing[a];
    view.originLps[a] = v.geometry.origin[a];
  }
  view.direction = v.geometry.direction;
  return view;
}

}  // namespace ui
