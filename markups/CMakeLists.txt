# The one markups library: the session's points, rulers, angles and curves as a plain model
# (markups.h, standard library only) and as Slicer .mrk.json files (markups_file.h, Qt Core
# JSON; json_file.h: the guarded JSON-file read the transfer-function and rays files share too),
# so sightline-cli links it without the GUI libraries and the workstation, the trace
# and the SR writer share it.
sightline_library(NAME markups SOURCES markups.cpp markups_file.cpp json_file.cpp curve_markup.cpp)
target_link_libraries(sightline_markups PUBLIC Sightline::picking Qt5::Core)
