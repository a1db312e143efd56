# Slicer Curve markups (markups/): hand-written files as Slicer writes them, round trips,
# and bad files refused naming the file.
sightline_add_test(NAME curve_markup_test LABELS unit TIMEOUT 60
  SOURCES curve_markup_test.cpp
  LIBS Sightline::markups)
