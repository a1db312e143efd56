// What cuts the volume away and what is drawn with it in the 3D view, as part of the study's
// document (ui/document/document_state.h): the crop box, the clip plane (clip in front of the
// slice), the scissors cuts and the opened surfaces. Plain values: each change is one
// undoable step, sessions and autosave write them (cuts_json.h), and applyCuts puts them into
// the one scene the renderer and the picker read (picking/scene.h).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "picking/scene.h"

namespace ui {

// A mesh opened with File > Open Surface: where it came from and how it is drawn.
struct SurfaceItem {
  std::string path;                        // the file (meshio::readMesh reads it again for a session)
  std::string name;                        // shown in the Surfaces panel
  double opacity = 0.5;                    // per crossing, [0, 1]
  std::array<double, 3> colour{0.9, 0.75, 0.3};
  bool visible = true;
  bool operator==(const SurfaceItem& o) const {
    return path == o.path && name == o.name && opacity == o.opacity && colour == o.colour && visible == o.visible;
  }
};

struct CutsState {
  std::string frameOfReferenceUid;                    // where the cuts' LPS points are ("" = any)
  std::optional<std::array<double, 6>> cropIndex;     // continuous voxel indices, as Scene::croppingIndex
  std::optional<picking::ClipPlane> clipPlane;        // keeps the half-space the normal points into
  std::optional<core::Vec3> markerLps;                // the picked point the clip plane was made at
  std::vector<picking::ScissorsCut> scissors;
  std::vector<SurfaceItem> surfaces;
  bool operator==(const CutsState& o) const;
  bool operator!=(const CutsState& o) const { return !(*this == o); }
  bool anyCut() const { return cropIndex || clipPlane || !scissors.empty(); }
};

}  // namespace ui
