// Writers for the mesh-file tests: the same triangles as STL (ascii, binary, any header),
// OBJ, PLY (ascii) and VTP (VTK's own writer), so each reader is checked against known input.
#pragma once
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "picking/surface.h"

namespace meshio_test {

inline core::Vec3 normalOf(const picking::TriangleMesh& m, const std::array<int, 3>& t) {
  return core::normalized(core::cross(m.verticesLps[t[1]] - m.verticesLps[t[0]], m.verticesLps[t[2]] - m.verticesLps[t[0]]));
}

inline void writeAsciiStl(const picking::TriangleMesh& m, const std::string& path, const std::string& name) {
  std::ofstream f(path);
  f.precision(17);
  f << "solid " << name << "\n";
  for (const auto& t : m.triangles) {
    const core::Vec3 n = normalOf(m, t);
    f << " facet normal " << n.x << " " << n.y << " " << n.z << "\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const core::Vec3& p = m.verticesLps[t[k]];
      f << "   vertex " << p.x << " " << p.y << " " << p.z << "\n";
    }
    f << "  endloop\n endfacet\n";
  }
  f << "endsolid " << name << "\n";
}

// Binary STL (float32 coordinates) with the given 80-byte header text; `sign` multiplies x
// and y (-1: write the mesh in RAS, as 3D Slicer does).
inline void writeBinaryStl(const picking::TriangleMesh& m, const std::string& path, const std::string& header,
                           double sign = 1) {
  std::ofstream f(path, std::ios::binary);
  char h[80] = {};
  std::memcpy(h, header.data(), std::min<std::size_t>(80, header.size()));
  f.write(h, 80);
  const std::uint32_t n = static_cast<std::uint32_t>(m.triangles.size());
  f.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    const core::Vec3 nn = normalOf(m, t);
    float rec[12] = {float(sign * nn.x), float(sign * nn.y), float(nn.z)};
    for (int k = 0; k < 3; ++k) {
      const core::Vec3& p = m.verticesLps[t[k]];
      rec[3 + 3 * k] = float(sign * p.x);
      rec[4 + 3 * k] = float(sign * p.y);
      rec[5 + 3 * k] = float(p.z);
    }
    f.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const std::uint16_t attr = 0;
    f.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

inline void writeObj(const picking::TriangleMesh& m, const std::string& path) {
  std::ofstream f(path);
  f.precision(17);
  f << "# icosphere\n";
  for (const auto& p : m.verticesLps) f << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : m.triangles) f << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

inline void writePly(const picking::TriangleMesh& m, const std::string& path) {
  std::ofstream f(path);
  f.precision(17);
  f << "ply\nformat ascii 1.0\nelement vertex " << m.verticesLps.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << m.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : m.verticesLps) f << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : m.triangles) f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

}  // namespace meshio_test
