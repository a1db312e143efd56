find_package(Qt5 REQUIRED COMPONENTS Core)

add_executable(sightline-cli
  cli/main.cpp
  cli/cmd_info.cpp
  cli/cmd_pick.cpp
  cli/cmd_bench_pick.cpp
  cli/volume_loading.cpp
  cli/cmd_demo.cpp
  cli/cmd_study.cpp
  cli/study_output.cpp
  cli/bench_sweep.cpp)
target_include_directories(sightline-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sightline-cli PRIVATE SIGHTLINE_VERSION="${PROJECT_VERSION}")
target_link_libraries(sightline-cli PRIVATE sightline_io sightline_picking sightline_phantom sightline_study sightline_tf_file Qt5::Core)
# Where `study` looks for the real volumes by default (--data overrides).
target_compile_definitions(sightline-cli PRIVATE SIGHTLINE_SHARED_DATA="${SIGHTLINE_SHARED_DATA}")
sightline_warnings(sightline-cli)

if(SIGHTLINE_GUI)
  add_executable(sightline gui/main.cpp)
  target_compile_definitions(sightline PRIVATE SIGHTLINE_VERSION="${PROJECT_VERSION}")
  target_link_libraries(sightline PRIVATE sightline_ui)
  sightline_warnings(sightline)
endif()
