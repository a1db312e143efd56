# Curved reformation against tubes of known radius along analytic centrelines, and the
# NRRD writer against ITK's NRRD reader.
sightline_add_test(NAME reformat_tests LABELS unit TIMEOUT 120
  SOURCES curved_reformat_test.cpp cross_section_test.cpp nrrd_file_test.cpp
  LIBS Sightline::reformat Sightline::phantom_model ${ITK_LIBRARIES})
