# Runs the whole pick study (seconds) and checks it against the analytic truth.
sightline_add_test(NAME study_tests LABELS unit TIMEOUT 300
  SOURCES truth_test.cpp study_test.cpp
  LIBS Sightline::accuracy)

# sightline-cli study end to end (JSON, --out files, refusing unrelated folders).
sightline_add_test(NAME study_cli_tests LABELS unit TIMEOUT 300
  SOURCES study_cli_test.cpp
  LIBS Qt5::Core sightline_test_support)
