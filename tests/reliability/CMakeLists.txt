# Broken and hostile input (issue 8): the real sightline-cli, as a child process, on a
# corpus the tests generate from phantom series.
find_package(GDCM REQUIRED)
sightline_add_test(NAME reliability_cli_test LABELS unit TIMEOUT 600
  SOURCES
    broken_corpus.cpp
    cli_expectations.cpp
    dicom_edit.cpp
    folder_hash.cpp
    process_runner.cpp
    cli_broken_input_test.cpp
    address_space_test.cpp
    header_corruption_test.cpp
  LIBS sightline_phantom gdcmMSFF)
target_compile_definitions(reliability_cli_test PRIVATE SIGHTLINE_CLI="$<TARGET_FILE:sightline-cli>")
add_dependencies(reliability_cli_test sightline-cli)
