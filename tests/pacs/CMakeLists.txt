# PACS tests (label pacs, and threads: their clients run on worker threads, under TSan in scripts/test): each binary starts its own Orthanc (orthanc_server.h) in a
# temporary folder and uploads phantom series through its REST API.
add_library(sightline_pacs_testing STATIC orthanc_server.cpp pacs_fixture.cpp)
target_link_libraries(sightline_pacs_testing PUBLIC Sightline::pacs Sightline::io Sightline::phantom GTest::gtest
  PRIVATE DCMTK::dcmdata Qt5::Core)
target_compile_definitions(sightline_pacs_testing PRIVATE SIGHTLINE_BINARY_DIR="${CMAKE_BINARY_DIR}")
sightline_warnings(sightline_pacs_testing)

sightline_add_test(NAME pacs_query_retrieve LABELS pacs threads TIMEOUT 120
  SOURCES pacs_query_retrieve_test.cpp
  LIBS sightline_pacs_testing sightline_test_support Qt5::Core)

sightline_add_test(NAME pacs_interrupted_retrieve LABELS pacs threads TIMEOUT 180
  SOURCES pacs_interrupted_retrieve_test.cpp
  LIBS sightline_pacs_testing)

sightline_add_test(NAME pacs_formats LABELS unit pacs threads TIMEOUT 60
  SOURCES pacs_formats_test.cpp http_response_test.cpp
  LIBS sightline_pacs_testing)

sightline_add_test(NAME pacs_sr LABELS pacs threads TIMEOUT 120
  SOURCES pacs_sr_test.cpp
  LIBS sightline_pacs_testing sightline_test_support Qt5::Core)

sightline_add_test(NAME pacs_https LABELS pacs threads TIMEOUT 120
  SOURCES pacs_https_test.cpp
  LIBS sightline_pacs_testing sightline_test_support)

sightline_add_test(NAME pacs_malformed LABELS pacs threads TIMEOUT 60
  SOURCES pacs_malformed_test.cpp
  LIBS sightline_pacs_testing sightline_test_support)

sightline_add_test(NAME pacs_dimse_tls LABELS pacs threads TIMEOUT 120
  SOURCES pacs_dimse_tls_test.cpp
  LIBS sightline_pacs_testing sightline_test_support Qt5::Core)

# The PACS GUI (File > Open from PACS, SR export, Store to PACS) under Xvfb: label gui too.
if(SIGHTLINE_GUI)
  sightline_add_test(NAME pacs_gui LABELS pacs gui TIMEOUT 180
    SOURCES pacs_gui_test.cpp
    LIBS sightline_pacs_testing Sightline::ui sightline_test_gui sightline_test_support Qt5::Test)
  sightline_vtk_autoinit(pacs_gui)
  # A study's SR and SEG through the PACS (issues 21, 22): stored from segment mode and the
  # ruler, listed and marked in File > Open from PACS, opened with the study's images.
  sightline_add_test(NAME pacs_objects_gui LABELS pacs gui TIMEOUT 300
    SOURCES pacs_objects_gui_test.cpp ../ui/workstation_fixture.cpp
    LIBS sightline_pacs_testing Sightline::ui Sightline::segment_dicom sightline_test_gui sightline_test_support
         Qt5::Test DCMTK::dcmdata)
  sightline_vtk_autoinit(pacs_objects_gui)
endif()

# Measurement reports read back (pacs/sr_reader, `sightline-cli sr`): phantom series and
# reports written in the test (DCMTK's SR API, pacs::writeMeasurementReport); no Orthanc.
sightline_add_test(NAME pacs_sr_reader LABELS unit pacs threads TIMEOUT 120
  SOURCES sr_reader_test.cpp
  LIBS Sightline::pacs Sightline::phantom Sightline::markups sightline_test_support DCMTK::dcmsr DCMTK::dcmdata Qt5::Core)

# Servers that trickle or die mid-retrieve, through a proxy in front of Orthanc (issue 25).
sightline_add_test(NAME pacs_hostile_server LABELS pacs threads TIMEOUT 120
  SOURCES pacs_hostile_server_test.cpp
  LIBS sightline_pacs_testing sightline_test_support)

# The GUI's retrieve-and-cancel path (ui::PacsWorker on its JobRunner thread, Qt Core only) over
# and over, both protocols (issue 25); `--runs N` by hand for more rounds (docs/reliability.md).
sightline_add_test(NAME pacs_cancel_stress LABELS pacs threads TIMEOUT 300
  SOURCES pacs_cancel_stress_test.cpp
  LIBS sightline_pacs_testing Sightline::workers Qt5::Core)
