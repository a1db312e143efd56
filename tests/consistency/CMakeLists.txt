# WYSIWYP consistency: the DVR image against the picker's compositing, under Xvfb (issue 6).
sightline_add_test(NAME consistency_test LABELS gui TIMEOUT 300
  SOURCES consistency_test.cpp smooth_phantom.cpp vtk_ray_reference.cpp offscreen_render.cpp
  LIBS Sightline::ui)
sightline_vtk_autoinit(consistency_test)
sightline_add_test(NAME vtk_adapter_test LABELS gui
  SOURCES adapter_test.cpp
  LIBS Sightline::ui)
sightline_vtk_autoinit(vtk_adapter_test)
sightline_add_test(NAME texture_memory_test LABELS gui
  SOURCES texture_memory_test.cpp
  LIBS Sightline::ui VTK::glew VTK::opengl)  # OpenGL queried directly
sightline_vtk_autoinit(texture_memory_test)
