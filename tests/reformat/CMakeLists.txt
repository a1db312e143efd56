# Curved reformation against tubes of known radius along analytic centrelines.
sightline_add_test(NAME reformat_tests LABELS unit TIMEOUT 120
  SOURCES curved_reformat_test.cpp cross_section_test.cpp
  LIBS Sightline::reformat Sightline::phantom_model)

# sightline-cli trace and cpr on a DICOM series from the phantom generator (needs the CLI).
sightline_add_test(NAME trace_cpr_cli_test LABELS unit TIMEOUT 120
  SOURCES cli_trace_cpr_test.cpp
  LIBS Sightline::markups Sightline::phantom sightline_test_support Qt5::Core ${ITK_LIBRARIES})
