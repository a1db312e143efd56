// Exact ray-triangle crossings (Moller-Trumbore) and a bounding-volume hierarchy per mesh.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "picking/mesh_keyed_cache.h"
#include "picking/surface.h"

namespace picking {

TriangleHit intersectTriangle(Vec3 o, Vec3 d, Vec3 a, Vec3 b, Vec3 c) {
  TriangleHit h;
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = core::cross(d, e2);
  const double det = core::dot(e1, p);
  // A ray in the triangle's plane (det == 0) does not cross it: it grazes, and a
  // rasteriser draws nothing there either.
  if (!(std::abs(det) > 0) || !std::isfinite(det)) return h;
  const double inv = 1.0 / det;
  const Vec3 t = o - a;
  const double u = core::dot(t, p) * inv;
  if (u < -kBarycentricSlack || u > 1 + kBarycentricSlack) return h;
  const Vec3 q = core::cross(t, e1);
  const double v = core::dot(d, q) * inv;
  if (v < -kBarycentricSlack || u + v > 1 + kBarycentricSlack) return h;
  h.s = core::dot(e2, q) * inv;
  h.u = u;
  h.v = v;
  h.hit = std::isfinite(h.s);
  return h;
}

namespace {

constexpr int kLeafSize = 4;
constexpr int kMaxDepth = 64;

}  // namespace

SurfaceBvh::SurfaceBvh(const TriangleMesh& mesh) {
  const int nv = static_cast<int>(mesh.verticesLps.size());
  for (const Vec3& v : mesh.verticesLps)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
      throw std::invalid_argument("the mesh has a vertex that is not a finite number");
  tris_.reserve(mesh.triangles.size());
  double extent = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= nv)
        throw std::invalid_argument("triangle " + std::to_string(i) + " uses vertex " + std::to_string(t[k]) +
                                    " of " + std::to_string(nv));
    tris_.push_back({mesh.verticesLps[t[0]], mesh.verticesLps[t[1]], mesh.verticesLps[t[2]], static_cast<int>(i)});
    for (int k = 0; k < 3; ++k) extent = std::max(extent, std::abs(mesh.verticesLps[t[k]][0]) +
                                                              std::abs(mesh.verticesLps[t[k]][1]) +
                                                              std::abs(mesh.verticesLps[t[k]][2]));
  }
  // Crossings of one ray this close are one: the same point found on two triangles that
  // share an edge or a vertex (double rounding there is ~1e-16 of the coordinates).
  mergeTolerance_ = 1e-9 * std::max(1.0, extent);
  if (!tris_.empty()) {
    nodes_.reserve(2 * tris_.size() / kLeafSize + 2);
    build(0, static_cast<int>(tris_.size()), 0);
  }
}

int SurfaceBvh::build(int first, int count, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Node node;
  node.lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
             std::numeric_limits<double>::infinity()};
  node.hi = {-node.lo[0], -node.lo[1], -node.lo[2]};
  std::array<double, 3> clo = node.lo, chi = node.hi;
  for (int i = first; i < first + count; ++i) {
    const Tri& t = tris_[i];
    for (int a = 0; a < 3; ++a) {
      node.lo[a] = std::min({node.lo[a], t.a[a], t.b[a], t.c[a]});
      node.hi[a] = std::max({node.hi[a], t.a[a], t.b[a], t.c[a]});
      const double centre = t.a[a] + t.b[a] + t.c[a];
      clo[a] = std::min(clo[a], centre);
      chi[a] = std::max(chi[a], centre);
    }
  }
  // Padded by the merge tolerance, so that rounding in the slab test never loses a
  // triangle that lies in a face of its box (a flat, axis-aligned mesh).
  for (int a = 0; a < 3; ++a) {
    node.lo[a] -= mergeTolerance_;
    node.hi[a] += mergeTolerance_;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (chi[a] - clo[a] > chi[axis] - clo[axis]) axis = a;
  if (count <= kLeafSize || depth >= kMaxDepth || !(chi[axis] > clo[axis])) {
    node.first = first;
    node.count = count;
    nodes_[index] = node;
    return index;
  }
  // Median split on the widest axis of the triangles' centres.
  const int half = count / 2;
  std::nth_element(tris_.begin() + first, tris_.begin() + first + half, tris_.begin() + first + count,
                   [axis](const Tri& x, const Tri& y) {
                     return x.a[axis] + x.b[axis] + x.c[axis] < y.a[axis] + y.b[axis] + y.c[axis];
                   });
  build(first, half, depth + 1);
  node.right = build(first + half, count - half, depth + 1);
  nodes_[index] = node;
  return index;
}

void SurfaceBvh::crossings(Vec3 o, Vec3 d, double sMin, double sMax, int surface,
                           std::vector<SurfaceCrossing>& out) const {
  if (nodes_.empty() || !(sMax >= sMin)) return;
  const std::size_t begin = out.size();
  const std::array<double, 3> inv = {1.0 / d.x, 1.0 / d.y, 1.0 / d.z};
  int stack[2 * kMaxDepth + 2];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    double t0 = sMin, t1 = sMax;
    bool inside = true;
    for (int a = 0; a < 3 && inside; ++a) {
      const double ta = (n.lo[a] - o[a]) * inv[a], tb = (n.hi[a] - o[a]) * inv[a];
      const double tn = std::min(ta, tb), tf = std::max(ta, tb);
      // NaN (the ray parallel to this slab, starting on its face) constrains nothing.
      if (tn > t0) t0 = tn;
      if (tf < t1) t1 = tf;
      if (d[a] == 0 && (o[a] < n.lo[a] || o[a] > n.hi[a])) inside = false;
      if (t0 > t1) inside = false;
    }
    if (!inside) continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        const Tri& t = tris_[i];
        const TriangleHit h = intersectTriangle(o, d, t.a, t.b, t.c);
        if (h.hit && h.s >= sMin && h.s <= sMax) out.push_back({h.s, surface, t.index, 0.0});
      }
    } else {
      stack[top++] = n.right;
      stack[top++] = static_cast<int>(&n - nodes_.data()) + 1;
    }
  }
  std::sort(out.begin() + begin, out.end(), [](const SurfaceCrossing& x, const SurfaceCrossing& y) {
    return x.s < y.s || (x.s == y.s && x.triangle < y.triangle);
  });
  // A crossing on an edge or vertex is found once per triangle there: keep the first.
  std::size_t w = begin;
  for (std::size_t i = begin; i < out.size(); ++i) {
    if (w > begin && out[i].s - out[w - 1].s <= mergeTolerance_) continue;
    out[w++] = out[i];
  }
  out.resize(w);
}

namespace {

// The hierarchy of each live mesh (picking/mesh_keyed_cache.h), built on first use.
class BvhCache {
 public:
  std::shared_ptr<const SurfaceBvh> of(const std::shared_ptr<const TriangleMesh>& mesh) {
    if (auto built = kept_.find(mesh)) return built;
    auto bvh = std::make_shared<const SurfaceBvh>(*mesh);  // outside the cache's lock: it may take a while
    kept_.keep(mesh, bvh);
    return bvh;
  }
  std::shared_ptr<const SurfaceBvh> find(const std::shared_ptr<const TriangleMesh>& mesh) { return kept_.find(mesh); }

 private:
  MeshKeyedCache<std::shared_ptr<const SurfaceBvh>> kept_;
};

BvhCache& cache() {
  static BvhCache theCache;
  return theCache;
}

}  // namespace

bool surfacePrepared(const std::shared_ptr<const TriangleMesh>& mesh) { return cache().find(mesh) != nullptr; }

std::vector<std::shared_ptr<const SurfaceBvh>> prepareSurfaces(const std::vector<Surface>& surfaces) {
  std::vector<std::shared_ptr<const SurfaceBvh>> out;
  out.reserve(surfaces.size());
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const std::string which = "surface " + std::to_string(i) + ": ";
    if (!surfaces[i].mesh) throw std::invalid_argument(which + "no mesh");
    if (!(surfaces[i].opacity >= 0 && surfaces[i].opacity <= 1))
      throw std::invalid_argument(which + "the opacity must be within [0, 1]");
    try {
      out.push_back(cache().of(surfaces[i].mesh));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(which + e.what());
    }
  }
  return out;
}

void crossSurfaces(const std::vector<Surface>& surfaces, const std::vector<std::shared_ptr<const SurfaceBvh>>& bvhs, Vec3 origin,
                   Vec3 unitDirection, std::vector<SurfaceCrossing>& out) {
  out.clear();
  for (std::size_t i = 0; i < surfaces.size() && i < bvhs.size(); ++i) {
    if (!(surfaces[i].opacity > 0)) continue;
    const std::size_t begin = out.size();
    bvhs[i]->crossings(origin, unitDirection, 0.0, std::numeric_limits<double>::infinity(), static_cast<int>(i), out);
    for (std::size_t k = begin; k < out.size(); ++k) out[k].opacity = std::min(1.0, surfaces[i].opacity);
  }
  std::stable_sort(out.begin(), out.end(), [](const SurfaceCrossing& x, const SurfaceCrossing& y) {
    return x.s < y.s || (x.s == y.s && x.surface < y.surface);
  });
}

}  // namespace picking
