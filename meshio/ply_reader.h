// PLY (ascii, binary little and big endian) read without VTK: vtkPLYReader 9.1 crashes on
// truncated or malformed files (a segmentation fault or a double free, seen with a vertex
// element without properties and with cut-off data), so a bad file must be refused before
// anything trusts its counts. Standard library only.
#pragma once
#include <string>

#include "picking/surface.h"

namespace meshio {

// Vertices x, y, z (any numeric type); faces from the `vertex_indices` (or `vertex_index`)
// list, polygons fanned into triangles; other elements and properties skipped. Throws
// std::runtime_error with the problem (without the path) for anything malformed.
picking::TriangleMesh readPly(const std::string& path);

}  // namespace meshio
