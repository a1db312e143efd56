# Runs the whole pick study (seconds) and checks it against the analytic truth.
sightline_add_test(NAME study_tests LABELS unit TIMEOUT 300
  SOURCES truth_test.cpp study_test.cpp
  LIBS sightline_study)
