# WYSIWYP consistency: the DVR image against the picker's compositing, under Xvfb (issue 6).
sightline_add_test(NAME consistency_test LABELS gui TIMEOUT 300
  SOURCES consistency_test.cpp smooth_phantom.cpp vtk_ray_reference.cpp offscreen_render.cpp
  LIBS sightline_ui)
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2 RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS consistency_test MODULES ${VTK_LIBRARIES})
sightline_add_test(NAME vtk_adapter_test LABELS gui
  SOURCES adapter_test.cpp
  LIBS sightline_ui)
vtk_module_autoinit(TARGETS vtk_adapter_test MODULES ${VTK_LIBRARIES})
