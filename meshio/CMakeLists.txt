# Surface meshes from files (STL, OBJ, PLY, VTP) as picking's plain triangles: VTK's readers,
# never Qt; linked by sightline-imaging (pick --mesh) and, later, the workstation.
sightline_library(NAME meshio SOURCES mesh_file.cpp ply_reader.cpp)
target_link_libraries(sightline_meshio PUBLIC Sightline::picking
  PRIVATE VTK::IOGeometry VTK::IOXML VTK::FiltersCore VTK::CommonDataModel VTK::CommonCore)
