# Phantom generator: CT-like anatomy with analytic ground truth (std-only model), written
# as real DICOM by GDCM (sightline_phantom).
add_library(sightline_phantom_model STATIC
  shapes.cpp
  model.cpp
  voxelize.cpp
  anatomy.cpp)
target_include_directories(sightline_phantom_model PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(sightline_phantom_model PUBLIC Threads::Threads)
sightline_warnings(sightline_phantom_model)

find_package(GDCM REQUIRED)
add_library(sightline_phantom STATIC
  decimal_string.cpp
  dicom_writer.cpp)
target_include_directories(sightline_phantom PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_phantom PUBLIC sightline_phantom_model PRIVATE gdcmMSFF)
sightline_warnings(sightline_phantom)
