# The markups library (markups/): hand-written files as Slicer writes them, round trips,
# lengths and angles against hand-computed geometry, and bad files refused naming the file.
sightline_add_test(NAME curve_markup_test LABELS unit TIMEOUT 60
  SOURCES curve_markup_test.cpp
  LIBS Sightline::markups)
sightline_add_test(NAME markups_file_test LABELS unit TIMEOUT 60
  SOURCES markups_file_test.cpp
  LIBS Sightline::markups)
sightline_add_test(NAME json_file_test LABELS unit TIMEOUT 60
  SOURCES json_file_test.cpp
  LIBS Sightline::markups)
