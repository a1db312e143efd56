// Adapts io's loaded volume to picking's non-owning view (no copy). Header-only and free
// of Qt/VTK so that sightline-cli can use it without the GUI libraries.
#pragma once
#include "io/volume.h"
#include "picking/scene.h"

namespace ui {

inline picking::VolumeView volumeView(const io::Volume& v) {
  picking::VolumeView view;
  view.voxels = v.data();
  view.type = v.type;
  view.rescale = v.rescale;
  view.grid = v.grid;
  return view;
}

}  // namespace ui
