# Geometry, voxel type and DICOM tag names shared by every module: C++ standard library only,
# so that picking and io can depend on it without pulling in a toolkit (docs/core.md).
sightline_library(NAME core SOURCES
  grid.cpp)
