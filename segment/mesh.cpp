#include "segment/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "core/atomic_file.h"

namespace segment {
namespace {

// Cube corner c at offset (c&1, (c>>1)&1, (c>>2)&1); the six tetrahedra around 0-7.
constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

}  // namespace

Mesh labelSurface(const LabelMap& map, uint8_t label, double blurVoxels, const Box* within) {
  Mesh mesh;
  const Box b = within ? *within : boundingBox(map, label);
  if (b.empty()) return mesh;
  const auto& d = map.grid.dims;
  // Lattice of voxel centres two beyond the box on each side: background all round, and room
  // for the blur to spread.
  constexpr int64_t kPad = 2;
  const int64_t lo[3] = {b.lo[0] - kPad, b.lo[1] - kPad, b.lo[2] - kPad};
  const int64_t n[3] = {b.hi[0] - b.lo[0] + 2 * kPad, b.hi[1] - b.lo[1] + 2 * kPad, b.hi[2] - b.lo[2] + 2 * kPad};
  const int64_t nx = n[0], nxy = n[0] * n[1];
  std::vector<float> f(size_t(nxy * n[2]), 0.0f);
  for (int64_t k = 0; k < n[2]; ++k)
    for (int64_t j = 0; j < n[1]; ++j)
      for (int64_t i = 0; i < n[0]; ++i) {
        const int64_t gi = lo[0] + i, gj = lo[1] + j, gk = lo[2] + k;
        if (gi < 0 || gj < 0 || gk < 0 || gi >= d[0] || gj >= d[1] || gk >= d[2]) continue;
        if (map.voxels[size_t(map.index(gi, gj, gk))] == label) f[size_t(i + nx * j + nxy * k)] = 1.0f;
      }
  if (blurVoxels > 0) {
    // A 3-tap Gaussian of sigma blurVoxels along each axis (0.5: weights 0.11, 0.79, 0.11).
    const double e = std::exp(-0.5 / (blurVoxels * blurVoxels));
    const float w = float(e / (1 + 2 * e)), c = 1 - 2 * w;
    const int64_t stride[3] = {1, nx, nxy};
    std::vector<float> line;
    for (int a = 0; a < 3; ++a) {
      const int bAxis = (a + 1) % 3, cAxis = (a + 2) % 3;
      line.resize(size_t(n[a]));
      for (int64_t y = 0; y < n[cAxis]; ++y)
        for (int64_t x = 0; x < n[bAxis]; ++x) {
          const int64_t base = x * stride[bAxis] + y * stride[cAxis];
          for (int64_t t = 0; t < n[a]; ++t) line[size_t(t)] = f[size_t(base + t * stride[a])];
          for (int64_t t = 1; t + 1 < n[a]; ++t)
            f[size_t(base + t * stride[a])] = c * line[size_t(t)] + w * (line[size_t(t - 1)] + line[size_t(t + 1)]);
        }
    }
  }
  // No lattice value exactly at the iso-value: every crossing lies strictly inside its edge.
  for (float& x : f)
    if (x == 0.5f) x = std::nextafter(0.5f, 1.0f);
  const core::Mat4 M = map.grid.indexToLpsMatrix();
  auto toLps = [&](double i, double j, double k) {
    const double x = double(lo[0]) + i, y = double(lo[1]) + j, z = double(lo[2]) + k;
    return core::Vec3{M[0] * x + M[1] * y + M[2] * z + M[3], M[4] * x + M[5] * y + M[6] * z + M[7],
                      M[8] * x + M[9] * y + M[10] * z + M[11]};
  };
  std::unordered_map<int64_t, int32_t> vertexOfEdge;
  auto vertex = [&](int64_t a, int64_t bb, const int64_t pa[3], const int64_t pb[3]) {
    // The edge is named by its lower lattice point and its direction (one of seven).
    const int64_t low = std::min(a, bb), delta = std::max(a, bb) - low;
    const int64_t code = delta == 1 ? 0 : delta == nx ? 1 : delta == nxy ? 2 : delta == 1 + nx ? 3 :
                         delta == 1 + nxy ? 4 : delta == nx + nxy ? 5 : 6;
    const int64_t id = low * 7 + code;
    auto it = vertexOfEdge.find(id);
    if (it != vertexOfEdge.end()) return it->second;
    const double fa = f[size_t(a)], fb = f[size_t(bb)];
    const double t = (0.5 - fa) / (fb - fa);
    const int32_t v = int32_t(mesh.verticesLps.size());
    mesh.verticesLps.push_back(toLps(double(pa[0]) + t * double(pb[0] - pa[0]), double(pa[1]) + t * double(pb[1] - pa[1]),
                                     double(pa[2]) + t * double(pb[2] - pa[2])));
    vertexOfEdge.emplace(id, v);
    return v;
  };
  auto emit = [&](int32_t a, int32_t bb, int32_t c, const core::Vec3& inside, const core::Vec3& outside) {
    const core::Vec3 &pa = mesh.verticesLps[size_t(a)], &pb = mesh.verticesLps[size_t(bb)], &pc = mesh.verticesLps[size_t(c)];
    const core::Vec3 normal = core::cross(pb - pa, pc - pa);
    if (core::dot(normal, outside - inside) < 0) std::swap(bb, c);
    mesh.triangles.push_back({a, bb, c});
  };
  for (int64_t k = 0; k + 1 < n[2]; ++k)
    for (int64_t j = 0; j + 1 < n[1]; ++j)
      for (int64_t i = 0; i + 1 < n[0]; ++i) {
        bool v[8];
        int count = 0;
        for (int c = 0; c < 8; ++c)
          count += v[c] = f[size_t((i + (c & 1)) + nx * (j + ((c >> 1) & 1)) + nxy * (k + ((c >> 2) & 1)))] > 0.5f;
        if (count == 0 || count == 8) continue;
        for (const auto& tet : kTets) {
          int insideCorners[4], outsideCorners[4], ni = 0, no = 0;
          for (int t = 0; t < 4; ++t) (v[tet[t]] ? insideCorners[ni++] : outsideCorners[no++]) = tet[t];
          if (ni == 0 || no == 0) continue;
          int64_t p[8][3];
          int64_t id[8];
          for (int t = 0; t < 4; ++t) {
            const int c = tet[t];
            p[c][0] = i + (c & 1);
            p[c][1] = j + ((c >> 1) & 1);
            p[c][2] = k + ((c >> 2) & 1);
            id[c] = p[c][0] + nx * p[c][1] + nxy * p[c][2];
          }
          core::Vec3 cin{0, 0, 0}, cout{0, 0, 0};
          for (int t = 0; t < ni; ++t) cin = cin + toLps(double(p[insideCorners[t]][0]), double(p[insideCorners[t]][1]), double(p[insideCorners[t]][2]));
          for (int t = 0; t < no; ++t) cout = cout + toLps(double(p[outsideCorners[t]][0]), double(p[outsideCorners[t]][1]), double(p[outsideCorners[t]][2]));
          cin = (1.0 / ni) * cin;
          cout = (1.0 / no) * cout;
          auto e = [&](int a, int bb) { return vertex(id[a], id[bb], p[a], p[bb]); };
          if (ni == 1 || no == 1) {
            const int apex = ni == 1 ? insideCorners[0] : outsideCorners[0];
            const int* others = ni == 1 ? outsideCorners : insideCorners;
            emit(e(apex, others[0]), e(apex, others[1]), e(apex, others[2]), cin, cout);
          } else {
            const int a0 = insideCorners[0], a1 = insideCorners[1], b0 = outsideCorners[0], b1 = outsideCorners[1];
            // The quad a0b0, a0b1, a1b1, a1b0 in cyclic order.
            const int32_t q0 = e(a0, b0), q1 = e(a0, b1), q2 = e(a1, b1), q3 = e(a1, b0);
            emit(q0, q1, q2, cin, cout);
            emit(q0, q2, q3, cin, cout);
          }
        }
      }
  return mesh;
}

double surfaceAreaMm2(const Mesh& m) {
  double a = 0;
  for (const auto& t : m.triangles) {
    const core::Vec3 &p = m.verticesLps[size_t(t[0])], &q = m.verticesLps[size_t(t[1])], &r = m.verticesLps[size_t(t[2])];
    a += 0.5 * core::norm(core::cross(q - p, r - p));
  }
  return a;
}

double enclosedVolumeMm3(const Mesh& m) {
  if (m.verticesLps.empty()) return 0;
  const core::Vec3 o = m.verticesLps.front();  // a reference point near the mesh keeps the digits
  double v = 0;
  for (const auto& t : m.triangles) {
    const core::Vec3 p = m.verticesLps[size_t(t[0])] - o, q = m.verticesLps[size_t(t[1])] - o, r = m.verticesLps[size_t(t[2])] - o;
    v += core::dot(p, core::cross(q, r));
  }
  return v / 6;
}

int64_t openOrInconsistentEdges(const Mesh& m) {
  std::map<std::pair<int32_t, int32_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[size_t(e)], t[size_t((e + 1) % 3)]}];
  int64_t bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    if (count != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  return bad;
}

namespace {

// The vertices in a coarse grid of cells, each with its box: the vertex furthest along a
// direction lies in a cell whose box reaches at least as far, so a search looks only into
// the few cells on the side it faces (exactly the vertex a scan of all of them finds).
class VertexCells {
 public:
  explicit VertexCells(const std::vector<core::Vec3>& v) : v_(v) {
    core::Vec3 lo = v[0], hi = v[0];
    for (const auto& p : v)
      for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
    // About 8 vertices a cell for a solid cloud, more for a surface's shell (whose cells are
    // few of the grid's): a search's band of cells beyond the best so far stays thin.
    const int n = std::clamp(int(std::cbrt(double(v.size()) / 8)), 16, 128);
    std::unordered_map<int, size_t> index;
    for (size_t i = 0; i < v.size(); ++i) {
      int key = 0;
      for (int c = 0; c < 3; ++c) {
        const double extent = hi[c] - lo[c];
        const int k = extent > 0 ? std::min(n - 1, int((v[i][c] - lo[c]) / extent * n)) : 0;
        key = key * n + k;
      }
      auto [it, added] = index.try_emplace(key, cells_.size());
      if (added) cells_.push_back({v[i], v[i], {}});
      Cell& cell = cells_[it->second];
      for (int c = 0; c < 3; ++c) cell.lo[c] = std::min(cell.lo[c], v[i][c]), cell.hi[c] = std::max(cell.hi[c], v[i][c]);
      cell.members.push_back(int32_t(i));
    }
    reach_.resize(cells_.size());
  }

  // The index of a vertex with the largest dot(u, v).
  int32_t furthest(const core::Vec3& u) {
    size_t top = 0;
    for (size_t k = 0; k < cells_.size(); ++k) {
      const Cell& c = cells_[k];
      reach_[k] = std::max(u.x * c.lo.x, u.x * c.hi.x) + std::max(u.y * c.lo.y, u.y * c.hi.y) +
                  std::max(u.z * c.lo.z, u.z * c.hi.z);
      if (reach_[k] > reach_[top]) top = k;
    }
    int32_t best = cells_[top].members[0];
    double bestDot = core::dot(u, v_[size_t(best)]);
    auto scan = [&](const Cell& c) {
      for (int32_t i : c.members) {
        const double x = core::dot(u, v_[size_t(i)]);
        if (x > bestDot || (x == bestDot && i < best)) bestDot = x, best = i;
      }
    };
    scan(cells_[top]);
    for (size_t k = 0; k < cells_.size(); ++k)
      if (k != top && reach_[k] >= bestDot) scan(cells_[k]);
    return best;
  }

 private:
  struct Cell {
    core::Vec3 lo, hi;
    std::vector<int32_t> members;
  };
  const std::vector<core::Vec3>& v_;
  std::vector<Cell> cells_;
  std::vector<double> reach_;
};

}  // namespace

double maxDiameterMm(const Mesh& m) {
  const auto& v = m.verticesLps;
  if (v.size() < 2) return 0;
  std::vector<int32_t> candidates;
  if (v.size() <= 3000) {
    for (size_t i = 0; i < v.size(); ++i) candidates.push_back(int32_t(i));
  } else {
    VertexCells cells(v);
    const int directions = 1000;  // a Fibonacci hemisphere; +/- gives both extremes
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (int d = 0; d < directions; ++d) {
      const double z = 1 - (d + 0.5) / directions;
      const double r = std::sqrt(1 - z * z);
      const core::Vec3 u{r * std::cos(golden * d), r * std::sin(golden * d), z};
      candidates.push_back(cells.furthest(u));
      candidates.push_back(cells.furthest(-1.0 * u));
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  }
  double best = 0;
  for (size_t a = 0; a < candidates.size(); ++a)
    for (size_t b = a + 1; b < candidates.size(); ++b) {
      const core::Vec3 d = v[size_t(candidates[a])] - v[size_t(candidates[b])];
      best = std::max(best, core::dot(d, d));
    }
  return std::sqrt(best);
}

void writeStl(const std::string& path, const Mesh& mesh, const std::string& name) {
  core::writeFileAtomically(path, [&](std::ostream& out) {
    char header[80] = {};
    const std::string h = ("SPACE=LPS " + name).substr(0, 79);
    std::memcpy(header, h.data(), h.size());
    out.write(header, 80);
    const uint32_t count = uint32_t(mesh.triangles.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : mesh.triangles) {
      const core::Vec3 &p = mesh.verticesLps[size_t(t[0])], &q = mesh.verticesLps[size_t(t[1])], &r = mesh.verticesLps[size_t(t[2])];
      const core::Vec3 nrm = core::normalized(core::cross(q - p, r - p));
      float f[12] = {float(nrm.x), float(nrm.y), float(nrm.z), float(p.x), float(p.y), float(p.z),
                     float(q.x),   float(q.y),   float(q.z),   float(r.x), float(r.y), float(r.z)};
      out.write(reinterpret_cast<const char*>(f), sizeof f);
      const uint16_t attribute = 0;
      out.write(reinterpret_cast<const char*>(&attribute), 2);
    }
  });
}

Mesh readStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  char header[80];
  uint32_t count = 0;
  in.read(header, 80);
  in.read(reinterpret_cast<char*>(&count), 4);
  Mesh m;
  std::map<std::array<float, 3>, int32_t> index;
  for (uint32_t t = 0; t < count && in; ++t) {
    float f[12];
    uint16_t attribute;
    in.read(reinterpret_cast<char*>(f), sizeof f);
    in.read(reinterpret_cast<char*>(&attribute), 2);
    std::array<int32_t, 3> tri;
    for (int c = 0; c < 3; ++c) {
      const std::array<float, 3> p{f[3 + 3 * c], f[4 + 3 * c], f[5 + 3 * c]};
      auto [it, fresh] = index.emplace(p, int32_t(m.verticesLps.size()));
      if (fresh) m.verticesLps.push_back({p[0], p[1], p[2]});
      tri[size_t(c)] = it->second;
    }
    m.triangles.push_back(tri);
  }
  if (!in) throw std::runtime_error(path + ": truncated STL");
  return m;
}

}  // namespace segment
