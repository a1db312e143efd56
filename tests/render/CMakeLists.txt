# The VTK-only layer (render/), built whenever SIGHTLINE_RENDER is on, the sanitizer build
# included. Label unit: no display needed (VTK objects are configured, never rendered).
sightline_add_test(NAME render_test LABELS unit TIMEOUT 120
  SOURCES vtk_adapter_test.cpp dvr_property_test.cpp mpr_geometry_test.cpp sample_quality_test.cpp
          click_spot_test.cpp
  LIBS Sightline::render)
sightline_vtk_autoinit(render_test)

# WYSIWYP consistency: the DVR image against the picker's compositing (issue 6). It renders,
# so it needs an X display (label gui) and is built with the GUI only.
if(SIGHTLINE_GUI)
  sightline_add_test(NAME consistency_test LABELS gui TIMEOUT 300
    SOURCES consistency_test.cpp smooth_phantom.cpp vtk_ray_reference.cpp offscreen_render.cpp
    LIBS Sightline::render)
  sightline_vtk_autoinit(consistency_test)
endif()
