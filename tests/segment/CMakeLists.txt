# Segmentation: growing from seeds and picks on analytic phantoms, edits, mesh, quantities.
sightline_add_test(NAME segment_tests LABELS unit TIMEOUT 300
  SOURCES grow_test.cpp
  LIBS Sightline::segment Sightline::phantom_model)
