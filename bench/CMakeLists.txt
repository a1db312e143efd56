# Benchmarks report figures (docs/performance.md); bench-smoke tests only check they run.

# Picking: every method beside the touch-only floor (docs/performance.md, "Picking").
add_executable(bench_pick bench_pick.cpp)
target_link_libraries(bench_pick PRIVATE Sightline::picking benchmark::benchmark)
sightline_warnings(bench_pick)
add_test(NAME bench_pick_smoke COMMAND bench_pick --smoke)
set_tests_properties(bench_pick_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# Loading: Sightline's loader beside cat, dcm2niix and ITK's series reader (docs/performance.md, "Loading").
add_executable(bench_load bench_load.cpp)
target_link_libraries(bench_load PRIVATE Sightline::io Sightline::phantom ${ITK_LIBRARIES})
sightline_warnings(bench_load)
# Sightline's reader in a process linking io only (its start-up is the product's).
add_executable(bench_load_child load_child.cpp)
target_link_libraries(bench_load_child PRIVATE Sightline::io)
sightline_warnings(bench_load_child)
add_dependencies(bench_load bench_load_child)
add_test(NAME bench_load_smoke COMMAND bench_load --smoke --root ${CMAKE_BINARY_DIR}/bench-load-smoke)
set_tests_properties(bench_load_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# DVR frame time at the cost-of-accuracy sample distances (docs/accuracy.md), offscreen.
if(SIGHTLINE_GUI)
  add_executable(bench_dvr dvr_frame_time.cpp)
  target_link_libraries(bench_dvr PRIVATE Sightline::ui)
  sightline_vtk_autoinit(bench_dvr)
  sightline_warnings(bench_dvr)
  add_test(NAME bench_dvr_smoke COMMAND bench_dvr --smoke)
  set_tests_properties(bench_dvr_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)
endif()

# Workstation: click-to-slice-shown latency and 3D frame time in the real window
# (docs/performance.md, "Workstation"); needs an X display.
if(SIGHTLINE_GUI)
  add_executable(bench_workstation workstation_latency.cpp)
  target_link_libraries(bench_workstation PRIVATE Sightline::ui Qt5::Test)
  sightline_vtk_autoinit(bench_workstation)
  sightline_warnings(bench_workstation)
  add_test(NAME bench_workstation_smoke COMMAND bench_workstation --smoke)
  set_tests_properties(bench_workstation_smoke PROPERTIES LABELS bench-smoke TIMEOUT 180)
  # What runs on the GUI thread for how long on a 512 x 512 x 140 CT (docs/performance.md,
  # "Busy cursor and the GUI thread").
  add_executable(bench_gui_thread gui_thread_work.cpp)
  target_link_libraries(bench_gui_thread PRIVATE Sightline::ui Sightline::phantom Qt5::Test)
  sightline_vtk_autoinit(bench_gui_thread)
  sightline_warnings(bench_gui_thread)
endif()

# Launch to the first image: the real workstation started on a written CT series, timed to its
# "first 3D image" log line beside the series's load alone, and its peak RSS
# (docs/performance.md, "Launch to the first image"); needs an X display.
if(SIGHTLINE_GUI)
  add_executable(bench_launch launch_first_image.cpp)
  target_link_libraries(bench_launch PRIVATE Sightline::phantom)
  target_compile_definitions(bench_launch PRIVATE SIGHTLINE_APP="$<TARGET_FILE:sightline>")
  add_dependencies(bench_launch sightline bench_load_child)
  sightline_warnings(bench_launch)
  add_test(NAME bench_launch_smoke COMMAND bench_launch --smoke WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(bench_launch_smoke PROPERTIES LABELS bench-smoke TIMEOUT 180)
endif()

# PACS retrieve: sightline-cli pacs get over DICOMweb and DIMSE beside curl and getscu, on
# a local Orthanc the benchmark starts (docs/performance.md, "PACS retrieve").
add_executable(bench_pacs_retrieve bench_pacs_retrieve.cpp)
target_link_libraries(bench_pacs_retrieve PRIVATE sightline_pacs_testing Sightline::phantom Qt5::Core)
target_compile_definitions(bench_pacs_retrieve PRIVATE SIGHTLINE_CLI="$<TARGET_FILE:sightline-cli>"
  SIGHTLINE_PACS_PROGRAM="$<TARGET_FILE:sightline-pacs>")
add_dependencies(bench_pacs_retrieve sightline-cli)
sightline_warnings(bench_pacs_retrieve)
add_test(NAME bench_pacs_retrieve_smoke COMMAND bench_pacs_retrieve --smoke)
set_tests_properties(bench_pacs_retrieve_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# Trace per mouse move and the curved-MPR pane's numerics (docs/performance.md, "Trace and CPR").
add_executable(bench_trace bench_trace.cpp)
target_link_libraries(bench_trace PRIVATE Sightline::picking Sightline::reformat benchmark::benchmark)
sightline_warnings(bench_trace)
add_test(NAME bench_trace_smoke COMMAND bench_trace --smoke)
set_tests_properties(bench_trace_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# Oblique planes and slabs through render::PlaneReslice, no display (docs/performance.md).
if(SIGHTLINE_RENDER)
  add_executable(bench_reslice reslice_time.cpp)
  target_link_libraries(bench_reslice PRIVATE Sightline::render)
  sightline_warnings(bench_reslice)
  add_test(NAME bench_reslice_smoke COMMAND bench_reslice --smoke)
  set_tests_properties(bench_reslice_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)
endif()

# The 512 x 512 x 2000 CT (and beyond the 3D texture limit) loaded, drawn, picked and resliced
# (docs/performance.md, "Loading"); offscreen, needs an X display.
if(SIGHTLINE_RENDER)
  add_executable(bench_big_volume big_volume.cpp)
  target_link_libraries(bench_big_volume PRIVATE Sightline::render Sightline::phantom)
  sightline_vtk_autoinit(bench_big_volume)
  sightline_warnings(bench_big_volume)
  add_test(NAME bench_big_volume_smoke COMMAND bench_big_volume --smoke WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(bench_big_volume_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)
endif()

# Segmentation: a ~30 ml structure grown, surfaced and measured in a 512^3 CT (docs/performance.md, "Segmentation").
add_executable(bench_segment bench_segment.cpp)
target_link_libraries(bench_segment PRIVATE Sightline::segment Sightline::phantom_model)
sightline_warnings(bench_segment)
add_test(NAME bench_segment_smoke COMMAND bench_segment --smoke)
set_tests_properties(bench_segment_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)

# Soak: the real window for a bounded time (studies opened in turn, rulers placed and undone,
# windows remade, retrieves cancelled against a local Orthanc); RSS growth, descriptors and
# threads (docs/reliability.md, "Soak"). Hand-run only, needs an X display: no ctest entry.
if(SIGHTLINE_GUI)
  add_executable(bench_soak bench_soak.cpp)
  target_link_libraries(bench_soak PRIVATE Sightline::ui sightline_pacs_testing Sightline::phantom Qt5::Widgets)
  sightline_vtk_autoinit(bench_soak)
  sightline_warnings(bench_soak)
endif()
