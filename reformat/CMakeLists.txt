# Curved reformation along a curve (straightened and stretched CPR, cross-sections with
# lumen measurements): C++ standard library only. The CLI and the GUI's curved-MPR pane share
# it; it samples through picking's value sampler. Its images are written by io/nrrd_writer.
sightline_library(NAME reformat SOURCES
  curve_frames.cpp
  volume_sampler.cpp
  curved_reformat.cpp
  cross_section.cpp)
target_link_libraries(sightline_reformat PUBLIC Sightline::picking)
