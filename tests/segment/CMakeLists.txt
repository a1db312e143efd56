# Segmentation: growing from seeds and picks on analytic phantoms, edits, mesh, quantities.
sightline_add_test(NAME segment_tests LABELS unit TIMEOUT 300
  SOURCES grow_test.cpp
  LIBS Sightline::segment Sightline::phantom_model)

# The real executable on phantoms written as DICOM: label, mesh, SEG (dciodvfy), refusals.
sightline_add_test(NAME segment_cli_tests LABELS unit TIMEOUT 300
  SOURCES segment_cli_test.cpp
  LIBS Sightline::segment_dicom Sightline::phantom sightline_test_support)
