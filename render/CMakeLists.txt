# The VTK rendering layer, no Qt: the volume adapter, plane geometry and the oblique reslice.
# sightline-cli links it (reslice) as well as the workstation.
sightline_library(NAME render SOURCES
  vtk_volume.cpp     # io::Volume as vtkImageData without copying
  slice_plane.cpp    # one oblique plane geometry (standard library only)
  plane_reslice.cpp  # thin planes and slabs through vtkImageReslice
  pick_slab.cpp      # the picked plane and its slab from the WYSIWYP interval
  oblique_frame.cpp) # double-oblique MPR: the three planes rotated about the crosshair
target_link_libraries(sightline_render PUBLIC Sightline::io Sightline::picking
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::ImagingCore)
