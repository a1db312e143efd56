# The two programs: thin layers of options over the modules.
add_executable(sightline-cli
  cli/main.cpp
  cli/cmd_info.cpp
  cli/cmd_pick.cpp
  cli/pick_scene.cpp
  cli/cmd_trace.cpp
  cli/rays_file.cpp
  cli/cmd_cpr.cpp
  cli/cmd_bench_pick.cpp
  cli/volume_loading.cpp
  cli/cmd_demo.cpp
  cli/cmd_study.cpp
  cli/study_output.cpp
  cli/bench_sweep.cpp
  cli/terminal_text.cpp
  cli/password_prompt.cpp
  cli/pacs_session.cpp
  cli/cmd_pacs.cpp
  cli/cmd_pacs_query.cpp
  cli/cmd_pacs_get.cpp)
target_include_directories(sightline-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sightline-cli PRIVATE SIGHTLINE_VERSION="${PROJECT_VERSION}")
target_link_libraries(sightline-cli PRIVATE Sightline::io Sightline::picking Sightline::phantom
  Sightline::accuracy Sightline::tf_file Sightline::pacs Sightline::markups Sightline::reformat Qt5::Core)
# reslice runs the workstation's own VTK reslice (render/, no Qt widgets).
if(SIGHTLINE_RENDER)
  target_sources(sightline-cli PRIVATE cli/cmd_reslice.cpp)
  target_link_libraries(sightline-cli PRIVATE Sightline::render)
  target_compile_definitions(sightline-cli PRIVATE SIGHTLINE_RENDER=1)
endif()
sightline_warnings(sightline-cli)

if(SIGHTLINE_GUI)
  add_executable(sightline gui/main.cpp)
  target_compile_definitions(sightline PRIVATE SIGHTLINE_VERSION="${PROJECT_VERSION}")
  target_link_libraries(sightline PRIVATE Sightline::ui)
  sightline_warnings(sightline)
endif()
