# The transfer-function file: Qt Core only, so sightline-cli links it in a build without the GUI.
sightline_library(NAME tf_file SOURCES tf_file.cpp)
target_link_libraries(sightline_tf_file PUBLIC Sightline::picking Qt5::Core)
# The Slicer markups file (points, rulers, angles): Qt Core only as well.
sightline_library(NAME markups_file SOURCES markups_file.cpp)
target_link_libraries(sightline_markups_file PUBLIC Sightline::picking Qt5::Core)
if(NOT SIGHTLINE_GUI)
  return()
endif()

# Qt widgets and VTK views. Adapts io's volume and picking's scene to VTK.
set(CMAKE_AUTOMOC ON)
sightline_library(NAME ui SOURCES
  main_window.cpp
  dvr_config.cpp
  pick_camera.cpp
  profile_plot.cpp
  tf_editor.cpp
  load_worker.cpp
  mpr_geometry.cpp
  mpr_scene.cpp
  mpr_view.cpp
  window_level.cpp
  study.cpp
  view_slice.cpp
  dvr_view.cpp
  pick_report.cpp
  demo_study.cpp
  help_text.cpp)
target_link_libraries(sightline_ui PUBLIC Sightline::render Sightline::io Sightline::picking Sightline::tf_file Sightline::markups_file Sightline::phantom
  Qt5::Widgets ${VTK_LIBRARIES})
sightline_vtk_autoinit(sightline_ui)
