# Tests of the phantom generator (added from tests/CMakeLists.txt, where ctest is enabled;
# the libraries themselves are in the parent folder, added before testing is enabled).
sightline_add_test(NAME phantom_model_test LABELS unit
  SOURCES shapes_test.cpp model_test.cpp
  LIBS sightline_phantom_model)

find_package(GDCM REQUIRED)
sightline_add_test(NAME phantom_dicom_test LABELS unit
  SOURCES dicom_writer_test.cpp dicom_read_back.cpp
  LIBS sightline_phantom gdcmMSFF)

# Drives the real executable.
sightline_add_test(NAME phantom_cli_demo_test LABELS unit
  SOURCES cli_demo_test.cpp dicom_read_back.cpp
  LIBS sightline_phantom gdcmMSFF)
target_compile_definitions(phantom_cli_demo_test PRIVATE SIGHTLINE_CLI="$<TARGET_FILE:sightline-cli>")
add_dependencies(phantom_cli_demo_test sightline-cli)
