# Curved reformation along a curve (straightened and stretched CPR, cross-sections with
# lumen measurements) and its NRRD output: C++ standard library only. The CLI and the GUI's
# curved-MPR pane share it; it samples through picking's trilinear sampler.
sightline_library(NAME reformat SOURCES
  curve_frames.cpp
  volume_sampler.cpp
  curved_reformat.cpp
  cross_section.cpp
  nrrd_file.cpp)
target_link_libraries(sightline_reformat PUBLIC Sightline::picking)
