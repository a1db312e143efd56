// The MPR planes as seen in the 3D view: each plane's cut with the volume's box drawn as a
// closed outline in the plane's colour (render/plane_outline.h), in LPS like the DVR.
#pragma once
#include <vector>

#include <vtkSmartPointer.h>

#include "core/grid.h"
#include "core/vec3.h"
#include "render/mpr_geometry.h"

class vtkActor;
class vtkPolyData;

namespace render {

struct OutlinedPlane {
  core::Vec3 pointLps, normalLps;
  Rgb colour;
};

class MprOutlines {
 public:
  MprOutlines();
  vtkActor* prop() const { return actor_; }
  void setPlanes(const core::Grid& grid, const std::vector<OutlinedPlane>& planes);
  void setShown(bool shown);
  bool shown() const;
  int outlineCount() const;  // closed outlines drawn (planes that cut the box)

 private:
  vtkSmartPointer<vtkPolyData> lines_;
  vtkSmartPointer<vtkActor> actor_;
};

}  // namespace render
