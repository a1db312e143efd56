// The surface of a label as a closed triangle mesh in LPS mm, and its STL file.
// Marching tetrahedra on the label's (lightly blurred) indicator (each cube of voxel centres cut into the six
// tetrahedra around its main diagonal, the same diagonal in every cube, so neighbouring cubes
// share their faces' cuts): vertices at the midpoints of lattice edges that cross the
// boundary, shared between the triangles that meet there. The surface of a piecewise-linear
// field on a consistent tetrahedralisation with no vertex at the iso-value is a closed
// 2-manifold: every edge is shared by exactly two triangles, outward-facing. Standard library only.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "segment/label_map.h"

namespace segment {

struct Mesh {
  std::vector<core::Vec3> verticesLps;
  std::vector<std::array<int32_t, 3>> triangles;  // counter-clockwise seen from outside
};

// blurVoxels: the label's indicator is first blurred by a 3-tap Gaussian of this sigma (in
// voxels, per axis) and cut at 0.5 with linear interpolation, which takes the voxel steps out
// of the surface (area within a few % of the smooth shape's) while flat faces stay at the
// voxel faces; 0: the binary indicator, vertices at edge midpoints.
// within: a box known to hold every voxel of the label (GrowResult::box) spares the scan of
// the whole map.
Mesh labelSurface(const LabelMap& map, uint8_t label, double blurVoxels = 0.5, const Box* within = nullptr);

double surfaceAreaMm2(const Mesh& mesh);
// Signed enclosed volume (divergence theorem), mm^3: positive for an outward-facing closed mesh.
double enclosedVolumeMm3(const Mesh& mesh);
// Edges used by other than exactly two triangles, or twice in the same direction (0: closed
// and consistently oriented).
int64_t openOrInconsistentEdges(const Mesh& mesh);
// Largest distance between two vertices: exact among the vertices extreme along 1000
// directions (so within 0.1 % of the true diameter).
double maxDiameterMm(const Mesh& mesh);

// Binary STL in LPS mm (header "SPACE=LPS ..."), written beside the path and renamed.
void writeStl(const std::string& path, const Mesh& mesh, const std::string& name = "sightline segment");
// Reads a binary STL back (for tests): one vertex per triangle corner, merged exactly.
Mesh readStl(const std::string& path);

}  // namespace segment
