# The VTK rendering layer, no Qt.
sightline_library(NAME render SOURCES
  vtk_volume.cpp)    # io::Volume as vtkImageData without copying
target_link_libraries(sightline_render PUBLIC Sightline::io Sightline::picking
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::ImagingCore)
