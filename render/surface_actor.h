// Surfaces (picking::Surface: triangles in LPS mm, opacity, colour) as VTK actors drawn with
// the DVR, and the renderer set-up that composites translucent geometry inside the ray-cast
// volume in depth order, as the picker does (docs/wysiwyp-consistency.md, "Surfaces").
#pragma once
#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <memory>

#include "picking/surface.h"

namespace render {

// The mesh as polydata in LPS (world coordinates: the actor needs no user matrix), laid out
// as render::SurfaceMapper uploads it: float points, triangles in 32-bit storage without those
// whose corners coincide in float (VTK never drew them), the cells' bounds computed. normals:
// with vertex normals, each the normalised sum of the unit normals of the triangles at the
// vertex (what vtkPolyDataNormals computes without splitting or consistency: the same shading).
vtkSmartPointer<vtkPolyData> surfacePolyData(const picking::TriangleMesh& mesh, bool normals = false);

// Builds the mesh's smooth polydata (with normals) ahead, e.g. on the worker that made the mesh
// (data objects only, no pipeline: safe off the GUI thread), and keeps it while the mesh lives
// (a cache keyed by the mesh's weak pointer, under a mutex), so that makeSurfaceActor with
// SurfaceLook::smooth builds nothing on the GUI thread. Returns it.
vtkSmartPointer<vtkPolyData> prepareSmoothSurface(const std::shared_ptr<const picking::TriangleMesh>& mesh);

struct SurfaceLook {
  bool lit = true;  // false: flat, unlit colour (ambient 1, diffuse 0): the consistency tests
  // Vertex normals averaged over the triangles (a segment's voxel-made surface looks smooth
  // instead of faceted); the triangles, and so what is picked, stay the same.
  bool smooth = false;
};
// An actor for the surface: its opacity and colour, both faces drawn (no culling), as the
// picker counts both.
vtkSmartPointer<vtkActor> makeSurfaceActor(const picking::Surface& surface, const SurfaceLook& look = {});

// Dual depth peeling with volumes (vtkRenderer::UseDepthPeelingForVolumes): translucent
// surfaces and the ray-cast volume composited in depth order. Without it VTK 9.1 draws
// translucent geometry first and the volume over it, cutting the rays at the surface's
// depth (measured: docs/wysiwyp-consistency.md). maxPeels: layers of surface per pixel.
// Turns the window's multisampling off, which peeling needs.
void enableTranslucentSurfacesInVolume(vtkRenderer* renderer, int maxPeels = 16);

}  // namespace render
