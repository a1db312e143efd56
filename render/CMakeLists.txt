# The VTK rendering layer under the Qt widgets: io's volume as VTK data, the DVR configured
# from picking's scene, the pick camera, MPR plane geometry and reslicing, window/level.
# VTK only, never Qt, so it builds and is tested without a display and under the sanitizers.
sightline_library(NAME render SOURCES
  vtk_volume.cpp
  dvr_config.cpp
  cpu_ray_caster.cpp   # VTK's CPU ray caster with its tables built ahead, no magnitude table
  ray_cast_tables.cpp  # those tables built on threads of our own, in slabs
  ray_cast_voxels.cpp  # the voxels they are built from
  shading_normals.cpp  # its shading normals, bit-equal to VTK 9.1's
  space_leap_min_max.cpp  # its space-leaping min-max volume, bit-equal to VTK 9.1's
  scissors_shader.cpp  # the scissors cut as a per-sample test in the ray caster
  renderer_choice.cpp  # GPU or CPU ray caster: Auto takes the CPU one on software OpenGL
  texture_partitions.cpp  # volumes beyond GL_MAX_3D_TEXTURE_SIZE drawn in blocks
  resident_blocks.cpp  # those blocks kept as one texture each, drawn back to front
  pick_camera.cpp
  mpr_geometry.cpp
  mpr_scene.cpp
  surface_actor.cpp  # meshes (picking::Surface) drawn translucent inside the DVR
  surface_mapper.cpp  # their OpenGL mapper, handed the buffers VTK would build
  view_slice.cpp
  window_level.cpp
  sample_quality.cpp
  click_spot.cpp
  measure_geometry.cpp  # what a view draws of a ruler or angle (standard library only)
  measure_overlay.cpp   # rulers and angles over a pane, on a layer of their own
  slice_plane.cpp    # one oblique plane geometry (standard library only)
  plane_reslice.cpp  # thin planes and slabs through vtkImageReslice
  pick_slab.cpp      # the picked plane and its slab from the WYSIWYP interval
  oblique_frame.cpp  # double-oblique MPR: the three planes rotated about the crosshair
  curve_overlay.cpp  # a traced curve in the 3D view and cut by an MPR plane
  reformat_image_scene.cpp  # a CPR or cross-section image with window/level and markers
  plane_outline.cpp  # a plane's cut with the volume's box (standard library only)
  crop_box_cut.cpp   # the crop box's cut by an MPR plane, and its faces moved (standard library only)
  crop_box_overlay.cpp  # that cut drawn over a pane
  mpr_outlines.cpp)  # the MPR planes outlined in the 3D view
target_link_libraries(sightline_render PUBLIC Sightline::io Sightline::picking Sightline::reformat ${SIGHTLINE_VTK_RENDER_LIBRARIES})
sightline_vtk_autoinit(sightline_render)
