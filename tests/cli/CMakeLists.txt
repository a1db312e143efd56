# Smoke tests of the real executables.
add_test(NAME cli_help COMMAND sightline-cli --help)
add_test(NAME cli_version COMMAND sightline-cli --version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "^sightline-cli ${PROJECT_VERSION}")
set_tests_properties(cli_help PROPERTIES PASS_REGULAR_EXPRESSION "sightline-cli pick")
set_tests_properties(cli_help cli_version PROPERTIES LABELS unit)

# The transfer-function file format shared by sightline-cli and the GUI (ui/tf_file; Qt Core
# only, built with or without the GUI, so it also runs under the sanitizers).
sightline_add_test(NAME tf_file_test LABELS unit TIMEOUT 60
  SOURCES tf_file_test.cpp
  LIBS Sightline::tf_file)
