// Surface meshes from files (STL ascii and binary, OBJ, PLY, VTP), as the plain triangles the
// picker and the renderer take (picking/surface.h). VTK's readers, never Qt.
// Coordinates are LPS mm, except an STL whose header says SPACE=RAS (as 3D Slicer writes
// it): its x and y are negated into LPS.
#pragma once
#include <string>

#include "picking/surface.h"

namespace meshio {

struct MeshFile {
  picking::TriangleMesh mesh;  // LPS mm; polygons triangulated, lines and points dropped
  std::string format;          // "stl", "obj", "ply", "vtp"
  bool flippedFromRas = false; // the STL header said SPACE=RAS
};

// By the file's extension (case-insensitive). Throws std::runtime_error with one line,
// "mesh PATH: problem", for a missing or unreadable file, an unknown extension, a file VTK
// cannot parse, no triangles, or a non-finite coordinate.
MeshFile readMesh(const std::string& path);

// Whether an STL file's header (the 80 bytes of a binary STL, the `solid` line of an ascii
// one) declares SPACE=RAS; false for SPACE=LPS or none.
bool stlHeaderSaysRas(const std::string& path);

}  // namespace meshio
