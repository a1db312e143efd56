# Segmentation (docs/segment.md): growing what a pick landed on, editing and measuring
# labels, their closed surface; C++ standard library only (reads core and picking types).
sightline_library(NAME segment SOURCES
  label_map.cpp
  grow.cpp
  edit.cpp
  mesh.cpp
  measure.cpp)
target_link_libraries(sightline_segment PUBLIC Sightline::core Sightline::picking)
