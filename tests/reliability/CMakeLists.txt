# Broken and hostile input (issue 8): the real sightline-cli, as a child process, on a
# corpus the tests generate from phantom series.
sightline_add_test(NAME reliability_cli_test LABELS unit TIMEOUT 600
  SOURCES
    broken_corpus.cpp
    cli_expectations.cpp
    dicom_edit.cpp
    folder_hash.cpp
    cli_broken_input_test.cpp
    address_space_test.cpp
    header_corruption_test.cpp
  LIBS sightline_test_support Sightline::phantom gdcmMSFF)

# The workstation's open dialog on a few broken folders (under Xvfb).
if(SIGHTLINE_GUI)
  sightline_add_test(NAME reliability_gui_open_test LABELS gui TIMEOUT 300
    SOURCES gui_open_broken_test.cpp broken_corpus.cpp dicom_edit.cpp folder_hash.cpp
    LIBS Sightline::ui Sightline::phantom gdcmMSFF sightline_test_gui Qt5::Test)
  sightline_vtk_autoinit(reliability_gui_open_test)
endif()

# Headers with control characters and invalid UTF-8 through every command that reads a series
# (issue 25): nothing raw on stdout or stderr.
sightline_add_test(NAME reliability_hostile_text LABELS unit TIMEOUT 300
  SOURCES cli_hostile_text_test.cpp broken_corpus.cpp dicom_edit.cpp
  LIBS sightline_test_support Sightline::phantom Sightline::pacs gdcmMSFF)
target_compile_definitions(reliability_hostile_text PRIVATE SIGHTLINE_RENDER=$<BOOL:${SIGHTLINE_RENDER}>)
