# Phantom generator: CT-like anatomy with analytic ground truth, written as real DICOM by GDCM.
find_package(GDCM REQUIRED)
add_library(sightline_phantom STATIC
  phantom.cpp)
target_include_directories(sightline_phantom PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_phantom PRIVATE gdcmMSFF)
sightline_warnings(sightline_phantom)
