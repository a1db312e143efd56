# sightline (the GUI) and sightline-cli: thin layers of options over the modules.
# sightline-cli is a dispatcher on the C++ standard library alone; it execs one of the lean
# programs below, each linking only what its commands need, so a command pays the start-up
# of only those libraries (docs/architecture.md, "sightline-cli: a dispatcher and lean
# programs"). The programs sit beside it in the build tree and under libexec/sightline/
# when installed (cmake/SightlineInstall.cmake).
file(RELATIVE_PATH SIGHTLINE_PROGRAMS_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
  ${CMAKE_INSTALL_FULL_LIBEXECDIR}/sightline)
set(SIGHTLINE_PROGRAMS_FROM_BIN ${SIGHTLINE_PROGRAMS_FROM_BIN} PARENT_SCOPE)  # tests/cli
# Text for terminals and JSON, standard library only: the dispatcher and every program.
add_library(sightline_cli_text STATIC cli/terminal_text.cpp cli/json_text.cpp)
target_include_directories(sightline_cli_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(sightline_cli_text PRIVATE ${PROJECT_SOURCE_DIR})  # core/dicom_uid.h, header only
sightline_warnings(sightline_cli_text)
add_executable(sightline-cli cli/main.cpp)
target_link_libraries(sightline-cli PRIVATE sightline_cli_text)
target_compile_definitions(sightline-cli PRIVATE SIGHTLINE_VERSION="${PROJECT_VERSION}"
  SIGHTLINE_PROGRAMS_FROM_BIN="${SIGHTLINE_PROGRAMS_FROM_BIN}"
  SIGHTLINE_RENDER=$<BOOL:${SIGHTLINE_RENDER}>)

# sightline_cli_program(NAME SOURCES ... LIBS ...): one lean program behind the dispatcher.
function(sightline_cli_program name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${P_SOURCES} cli/program_main.cpp)
  target_compile_definitions(${name} PRIVATE SIGHTLINE_VERSION="${PROJECT_VERSION}")
  target_link_libraries(${name} PRIVATE sightline_cli_text ${P_LIBS})
  sightline_warnings(${name})
  add_dependencies(sightline-cli ${name})  # building sightline-cli builds what it runs
endfunction()

# pacs: DCMTK and Qt Core/Network only (no ITK, GDCM, VTK).
sightline_cli_program(sightline-pacs
  SOURCES cli/pacs_main.cpp cli/password_prompt.cpp cli/pacs_session.cpp cli/cmd_pacs.cpp
    cli/cmd_pacs_query.cpp cli/cmd_pacs_get.cpp
  LIBS Sightline::pacs Qt5::Core)
# info: io alone (ITK, GDCM); its JSON is written by cli/json_text, not Qt.
sightline_cli_program(sightline-info
  SOURCES cli/info_main.cpp cli/cmd_info.cpp
  LIBS Sightline::io)
# The imaging commands: everything that loads a volume, and the phantom and accuracy tools.
sightline_cli_program(sightline-imaging
  SOURCES cli/imaging_main.cpp cli/cmd_pick.cpp cli/pick_scene.cpp cli/cmd_trace.cpp
    cli/rays_file.cpp cli/cmd_cpr.cpp cli/cmd_bench_pick.cpp cli/volume_loading.cpp
    cli/cmd_demo.cpp cli/cmd_study.cpp cli/study_output.cpp cli/bench_sweep.cpp
    cli/cmd_sr.cpp  # sr: io's folder scan picks the series, pacs/ reads the report
    cli/cmd_segment.cpp  # segment: grow from a pick or seed; label NRRD, STL, DICOM SEG
  LIBS Sightline::segment_dicom Sightline::io Sightline::picking Sightline::phantom Sightline::accuracy
    Sightline::tf_file Sightline::pacs Sightline::markups Sightline::reformat Qt5::Core)
# reslice runs the workstation's own VTK reslice (render/, no Qt widgets).
if(SIGHTLINE_RENDER)
  target_sources(sightline-imaging PRIVATE cli/cmd_reslice.cpp)
  target_link_libraries(sightline-imaging PRIVATE Sightline::render)
  target_link_libraries(sightline-imaging PRIVATE Sightline::meshio)  # pick --mesh
  target_compile_definitions(sightline-imaging PRIVATE SIGHTLINE_RENDER=1)
endif()
sightline_warnings(sightline-cli)

if(SIGHTLINE_GUI)
  add_executable(sightline gui/main.cpp)
  target_compile_definitions(sightline PRIVATE SIGHTLINE_VERSION="${PROJECT_VERSION}")
  target_link_libraries(sightline PRIVATE Sightline::ui)
  sightline_warnings(sightline)
endif()
