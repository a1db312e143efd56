# The phantom generator behind `sightline-cli demo`, the demo study and the accuracy study:
# CT-like anatomy with analytic ground truth (phantom_model, std only), written as real
# DICOM by GDCM (phantom).
sightline_library(NAME phantom_model SOURCES
  shapes.cpp
  model.cpp
  voxelize.cpp
  centreline.cpp
  anatomy.cpp)
target_link_libraries(sightline_phantom_model PUBLIC Sightline::core Threads::Threads)

sightline_library(NAME phantom SOURCES
  decimal_string.cpp
  dicom_writer.cpp)
target_link_libraries(sightline_phantom PUBLIC Sightline::phantom_model PRIVATE gdcmMSFF)
