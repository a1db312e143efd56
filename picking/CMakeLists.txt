# The picking service: C++ standard library only (no Qt, VTK or ITK).
sightline_library(NAME picking SOURCES
  transfer_function.cpp
  presets.cpp
  ray.cpp
  ray_clip.cpp
  opacity_table.cpp
  sampling.cpp
  compositing.cpp
  wysiwyp_intervals.cpp
  baselines.cpp
  picker.cpp
  neighbourhood.cpp
  benchmark_rays.cpp
  polyline.cpp
  recentre.cpp
  trace.cpp
  pick.cpp
  scissors.cpp       # the view-extruded polygon cut (issue 23)
  scissors_planes.cpp  # ... as clip planes where that is exact (the CPU ray caster)
  surface_bvh.cpp    # meshes in the scene: exact crossings, a BVH per mesh
  surface_pick.cpp)  # volume samples and surface crossings in one compositing
target_link_libraries(sightline_picking PUBLIC Sightline::core)
