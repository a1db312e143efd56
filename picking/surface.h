// Surfaces in the scene (the paper's section 4.4): triangle meshes in LPS mm, drawn with the
// volume at their own opacity and colour, and simulated by the picker in the same ray as the
// volume. Each crossing of the ray with a triangle is an infinitely thin interval whose jump
// is the surface's opacity times the transparency left there (docs/picking.md, "Surfaces").
// Standard library only: readers (meshio/) hand plain triangles over.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "picking/ray.h"

namespace picking {

// Vertices in LPS mm; triangles index them (counter-clockwise seen from outside, though
// both faces count: the renderer draws both).
struct TriangleMesh {
  std::vector<Vec3> verticesLps;
  std::vector<std::array<int, 3>> triangles;
};

struct Surface {
  std::shared_ptr<const TriangleMesh> mesh;  // shared: scenes are copied, meshes are not
  double opacity = 1.0;                      // per crossing, in [0, 1]; not corrected for any step
  std::array<double, 3> colour{1, 1, 1};     // for the renderer; does not affect picking
  std::string name;                          // e.g. the file it came from
};

// One crossing of a ray with a surface: s in mm along the unit ray direction.
struct SurfaceCrossing {
  double s = 0;
  int surface = -1;   // index into Scene::surfaces
  int triangle = -1;  // the triangle that was hit (the first of several sharing an edge)
  double opacity = 0;
};

// Moller-Trumbore in double, with the triangle's barycentric range widened by a relative
// kBarycentricSlack so that a ray through a shared edge or vertex hits at least one of
// the triangles there (the duplicates are merged afterwards, see SurfaceBvh).
struct TriangleHit {
  bool hit = false;
  double s = 0, u = 0, v = 0;
};
constexpr double kBarycentricSlack = 1e-10;
TriangleHit intersectTriangle(Vec3 origin, Vec3 unitDirection, Vec3 a, Vec3 b, Vec3 c);

// A bounding-volume hierarchy over one mesh (binned surface-area split, 4 triangles a leaf):
// every crossing of a ray in microseconds for a 100k-triangle mesh.
class SurfaceBvh {
 public:
  // Throws std::invalid_argument for a vertex index out of range or a non-finite vertex.
  explicit SurfaceBvh(const TriangleMesh& mesh);
  // Appends every crossing with s in [sMin, sMax] to out (surface index `surface`, opacity
  // left 0), sorted by s; crossings of one ray closer than mergeToleranceMm() (a ray
  // through an edge or a vertex shared by several triangles) count once.
  void crossings(Vec3 origin, Vec3 unitDirection, double sMin, double sMax, int surface,
                 std::vector<SurfaceCrossing>& out) const;
  double mergeToleranceMm() const { return mergeTolerance_; }
  int triangleCount() const { return static_cast<int>(tris_.size()); }
  int nodeCount() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    std::array<double, 3> lo, hi;
    int first = 0, count = 0;  // leaf: triangles [first, first + count); inner: count = 0
    int right = 0;             // inner: the right child (the left one is this + 1)
  };
  struct Tri {
    Vec3 a, b, c;
    int index;
  };
  int build(int first, int count, int depth);
  std::vector<Node> nodes_;
  std::vector<Tri> tris_;
  double mergeTolerance_ = 1e-9;
};

// One hierarchy per surface; throws std::invalid_argument for a surface without a mesh, an
// opacity outside [0, 1] or a mesh SurfaceBvh refuses ("surface N: ...").
// Meshes are immutable and shared, so a mesh's hierarchy is built once and kept while the mesh
// lives (a cache keyed by the mesh, safe across threads): a pick on a scene whose surfaces have
// not changed builds nothing.
std::vector<std::shared_ptr<const SurfaceBvh>> prepareSurfaces(const std::vector<Surface>& surfaces);
// Whether the mesh's hierarchy is built and kept (prepareSurfaces then builds nothing for it).
// A worker that makes a mesh calls prepareSurfaces on it, so the first pick after does not.
bool surfacePrepared(const std::shared_ptr<const TriangleMesh>& mesh);

// Every crossing of the ray (s >= 0) with every surface of non-zero opacity, front to back
// (equal s: lower surface index first), opacity filled in. `bvhs` holds one per surface.
void crossSurfaces(const std::vector<Surface>& surfaces, const std::vector<std::shared_ptr<const SurfaceBvh>>& bvhs,
                   Vec3 origin, Vec3 unitDirection, std::vector<SurfaceCrossing>& out);

}  // namespace picking
