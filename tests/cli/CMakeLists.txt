# Smoke tests of the real executables.
add_test(NAME cli_help COMMAND sightline-cli --help)
add_test(NAME cli_version COMMAND sightline-cli --version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "^sightline-cli ${PROJECT_VERSION}")
set_tests_properties(cli_help PROPERTIES PASS_REGULAR_EXPRESSION "sightline-cli pick")
set_tests_properties(cli_help cli_version PROPERTIES LABELS unit)

# The transfer-function file format shared by sightline-cli and the GUI (ui/rendering/tf_file; Qt Core
# only, built with or without the GUI, so it also runs under the sanitizers).
sightline_add_test(NAME tf_file_test LABELS unit TIMEOUT 60
  SOURCES tf_file_test.cpp
  LIBS Sightline::tf_file)

# The dispatcher and its lean programs (app/CMakeLists.txt): layouts, pass-through, links.
set(SIGHTLINE_CLI_PROGRAM_PATHS
  SIGHTLINE_CLI_PROGRAM="$<TARGET_FILE:sightline-cli>"
  SIGHTLINE_PACS_PROGRAM="$<TARGET_FILE:sightline-pacs>"
  SIGHTLINE_INFO_PROGRAM="$<TARGET_FILE:sightline-info>"
  SIGHTLINE_IMAGING_PROGRAM="$<TARGET_FILE:sightline-imaging>")
sightline_add_test(NAME dispatcher_test LABELS unit TIMEOUT 60
  SOURCES dispatcher_test.cpp
  LIBS sightline_test_support Sightline::phantom Qt5::Core)
target_compile_definitions(dispatcher_test PRIVATE ${SIGHTLINE_CLI_PROGRAM_PATHS}
  SIGHTLINE_PROGRAMS_FROM_BIN="${SIGHTLINE_PROGRAMS_FROM_BIN}" SIGHTLINE_RENDER=$<BOOL:${SIGHTLINE_RENDER}>)
sightline_add_test(NAME program_links_test LABELS unit TIMEOUT 60
  SOURCES program_links_test.cpp
  LIBS sightline_test_support)
target_compile_definitions(program_links_test PRIVATE ${SIGHTLINE_CLI_PROGRAM_PATHS})
sightline_add_test(NAME json_text_test LABELS unit TIMEOUT 60
  SOURCES json_text_test.cpp
  LIBS sightline_cli_text Qt5::Core)
