# Slicer markups files for curves: Qt Core only (JSON), so sightline-cli links it without
# the GUI libraries, and the workstation saves and loads traced curves with the same code.
sightline_library(NAME markups SOURCES curve_markup.cpp)
target_link_libraries(sightline_markups PUBLIC Sightline::picking Qt5::Core)
