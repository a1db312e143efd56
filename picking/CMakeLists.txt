# The picking service: C++ standard library only (no Qt, VTK or ITK).
add_library(sightline_picking STATIC
  transfer_function.cpp
  ray.cpp
  pick.cpp)
target_include_directories(sightline_picking PUBLIC ${PROJECT_SOURCE_DIR})
sightline_warnings(sightline_picking)
