# The picking service: C++ standard library only (no Qt, VTK or ITK).
add_library(sightline_picking STATIC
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
  pick.cpp)
target_include_directories(sightline_picking PUBLIC ${PROJECT_SOURCE_DIR})
sightline_warnings(sightline_picking)
