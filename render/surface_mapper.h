// The mapper of render::surfacePolyData's surfaces: VTK's own OpenGL polydata mapper, handed
// the buffers it would build, so that the GUI thread (which owns the OpenGL context) only
// uploads them. VTK 9.1 otherwise converts the points to float with a shift and scale (their
// extent is over 31.6 mm) and walks the cell array to build the index buffer, growing it a
// triangle at a time: 0.9 s of the first frame with a 6.1 M-triangle segment
// (docs/performance.md, "The segment grow on a worker").
#pragma once
#include <vtkOpenGLPolyDataMapper.h>

namespace render {

// Input: float points (uploaded as they are, no shift and scale: LPS millimetres lose nothing
// that matters in float) and triangles in 32-bit storage, none with coinciding corners (the
// ones VTK's index buffer leaves out): their connectivity is the index buffer. Anything else
// (other cells, wireframe, edges) goes VTK's way.
class SurfaceMapper : public vtkOpenGLPolyDataMapper {
 public:
  static SurfaceMapper* New();
  vtkTypeMacro(SurfaceMapper, vtkOpenGLPolyDataMapper)

 protected:
  SurfaceMapper();
  void BuildIBO(vtkRenderer* ren, vtkActor* act, vtkPolyData* poly) override;
};

}  // namespace render
