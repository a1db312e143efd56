# The VTK-only layer (render/), built whenever SIGHTLINE_RENDER is on, the sanitizer build
# included. Label unit: no display needed (VTK objects are configured, never rendered).
sightline_add_test(NAME render_test LABELS unit TIMEOUT 120
  SOURCES vtk_adapter_test.cpp dvr_property_test.cpp mpr_geometry_test.cpp sample_quality_test.cpp
          click_spot_test.cpp texture_partitions_test.cpp surface_normals_test.cpp
  LIBS Sightline::render)
sightline_vtk_autoinit(render_test)
# The CPU ray caster's tables built on our threads against VTK's own (issue 24); label
# threads: they are built on several at once.
sightline_add_test(NAME ray_cast_tables_test LABELS unit threads TIMEOUT 120
  SOURCES ray_cast_tables_test.cpp
  LIBS Sightline::render)
sightline_vtk_autoinit(ray_cast_tables_test)
# What a view draws of a ruler or angle (render/measure_geometry; standard library only).
sightline_add_test(NAME render_measure_geometry LABELS unit TIMEOUT 60
  SOURCES measure_geometry_test.cpp
  LIBS Sightline::render)

# WYSIWYP consistency: the DVR image against the picker's compositing (issue 6). It renders,
# so it needs an X display (label gui) and is built with the GUI only.
if(SIGHTLINE_GUI)
  sightline_add_test(NAME consistency_test LABELS gui TIMEOUT 300
    SOURCES consistency_test.cpp smooth_phantom.cpp vtk_ray_reference.cpp offscreen_render.cpp
    LIBS Sightline::render)
  sightline_vtk_autoinit(consistency_test)
  # Translucent surfaces inside the DVR against the picker's compositing (issue 23).
  sightline_add_test(NAME surface_consistency_test LABELS gui TIMEOUT 300
    SOURCES surface_consistency_test.cpp smooth_phantom.cpp
    LIBS Sightline::render)
  sightline_vtk_autoinit(surface_consistency_test)
  # The surface's buffers handed to VTK (render/surface_mapper) against VTK's own mapper (issue 24).
  sightline_add_test(NAME surface_upload_test LABELS gui TIMEOUT 120
    SOURCES surface_upload_test.cpp smooth_phantom.cpp
    LIBS Sightline::render)
  sightline_vtk_autoinit(surface_upload_test)
  # The CPU ray caster with our normals and no magnitude table against VTK's own (issue 24).
  sightline_add_test(NAME cpu_ray_caster_test LABELS gui TIMEOUT 120
    SOURCES cpu_ray_caster_test.cpp
    LIBS Sightline::render)
  sightline_vtk_autoinit(cpu_ray_caster_test)
  # The DVR's 3D texture read back from OpenGL: 2 bytes per voxel for int16 volumes.
  sightline_add_test(NAME texture_memory_test LABELS gui
    SOURCES texture_memory_test.cpp
    LIBS Sightline::render VTK::glew VTK::opengl)  # OpenGL queried directly
  sightline_vtk_autoinit(texture_memory_test)
endif()

# render/ without a display: plane geometry and the VTK reslice against the tests' own
# trilinear sampling; sightline-cli reslice end to end; a real MR against dcm2niix's volume.
add_library(sightline_render_testing STATIC trilinear_reference.cpp reslice_phantoms.cpp nrrd_read_back.cpp)
target_link_libraries(sightline_render_testing PUBLIC Sightline::render sightline_io_testing Sightline::phantom GTest::gtest)
target_compile_definitions(sightline_render_testing PRIVATE SIGHTLINE_BINARY_DIR="${CMAKE_BINARY_DIR}")
sightline_warnings(sightline_render_testing)

sightline_add_test(NAME render_slice_plane LABELS unit TIMEOUT 60
  SOURCES slice_plane_test.cpp
  LIBS Sightline::render)

sightline_add_test(NAME render_reslice LABELS unit TIMEOUT 120
  SOURCES reslice_test.cpp
  LIBS Sightline::render sightline_render_testing)

# Drives the real executable; reads its NRRD back through ITK.
sightline_add_test(NAME render_cli_reslice LABELS unit TIMEOUT 120
  SOURCES cli_reslice_test.cpp
  LIBS sightline_render_testing sightline_test_support)

sightline_add_test(NAME render_reslice_data LABELS data TIMEOUT 120
  SOURCES reslice_data_test.cpp
  LIBS sightline_render_testing sightline_test_support)

sightline_add_test(NAME render_pick_slab LABELS unit TIMEOUT 60
  SOURCES pick_slab_test.cpp
  LIBS Sightline::render Sightline::phantom)

sightline_add_test(NAME render_oblique_frame LABELS unit TIMEOUT 60
  SOURCES oblique_frame_test.cpp
  LIBS Sightline::render)

sightline_add_test(NAME render_plane_outline LABELS unit TIMEOUT 60
  SOURCES plane_outline_test.cpp
  LIBS Sightline::render)
sightline_add_test(NAME render_crop_box_cut LABELS unit TIMEOUT 60
  SOURCES crop_box_cut_test.cpp
  LIBS Sightline::render)
# What an MPR pane shows of a curve and edits on it (render/curve_overlay's slab clip).
sightline_add_test(NAME render_curve_slab LABELS unit TIMEOUT 60
  SOURCES curve_slab_test.cpp
  LIBS Sightline::render)
