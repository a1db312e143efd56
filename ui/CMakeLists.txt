# The transfer-function file: Qt Core only, so sightline-cli links it in a build without the GUI.
find_package(Qt5 REQUIRED COMPONENTS Core)
add_library(sightline_tf_file STATIC tf_file.cpp)
target_include_directories(sightline_tf_file PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_tf_file PUBLIC sightline_picking Qt5::Core)
sightline_warnings(sightline_tf_file)
if(NOT SIGHTLINE_GUI)
  return()
endif()

# Qt widgets and VTK views. Adapts io's volume and picking's scene to VTK.
find_package(Qt5 REQUIRED COMPONENTS Widgets)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms ImagingCore InteractionStyle
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  RenderingAnnotation RenderingFreeType GUISupportQt IOImage
  RenderingImage InteractionWidgets)
set(CMAKE_AUTOMOC ON)
add_library(sightline_ui STATIC
  main_window.cpp
  vtk_volume.cpp
  dvr_config.cpp
  pick_camera.cpp
  markups_export.cpp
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
target_include_directories(sightline_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_ui PUBLIC sightline_io sightline_picking sightline_tf_file sightline_phantom Qt5::Widgets ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS sightline_ui MODULES ${VTK_LIBRARIES})
sightline_warnings(sightline_ui)
