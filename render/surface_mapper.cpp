#include "render/surface_mapper.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLIndexBufferObject.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkTypeInt32Array.h>

namespace render {

vtkStandardNewMacro(SurfaceMapper);

SurfaceMapper::SurfaceMapper() { SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE); }

void SurfaceMapper::BuildIBO(vtkRenderer* ren, vtkActor* act, vtkPolyData* poly) {
  vtkCellArray* polys = poly->GetPolys();
  vtkProperty* p = act->GetProperty();
  const bool trianglesOnly = poly->GetNumberOfVerts() == 0 && poly->GetNumberOfLines() == 0 &&
                             poly->GetNumberOfStrips() == 0 && !polys->IsStorage64Bit() &&
                             polys->GetNumberOfConnectivityIds() == 3 * polys->GetNumberOfCells();
  if (!trianglesOnly || p->GetRepresentation() != VTK_SURFACE || p->GetEdgeVisibility() || p->GetVertexVisibility() ||
      poly->GetPointData()->GetAttribute(vtkDataSetAttributes::EDGEFLAG)) {
    Superclass::BuildIBO(ren, act, poly);
    return;
  }
  IBOBuildState.Clear();  // VTK's way rebuilds if it is taken again
  for (int kind : {PrimitivePoints, PrimitiveLines, PrimitiveTriStrips, PrimitiveVertices})
    Primitives[kind].IBO->IndexCount = 0;
  vtkTypeInt32Array* connectivity = polys->GetConnectivityArray32();
  const auto count = static_cast<size_t>(connectivity->GetNumberOfValues());
  vtkOpenGLIndexBufferObject* ibo = Primitives[PrimitiveTris].IBO;
  ibo->IndexCount = 0;
  if (count == 0) return;
  // Non-negative int32 ids are the unsigned ints VTK's own index buffer holds.
  ibo->Upload(reinterpret_cast<const unsigned int*>(connectivity->GetPointer(0)), count,
              vtkOpenGLIndexBufferObject::ElementArrayBuffer);
  ibo->IndexCount = count;
}

}  // namespace render
