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
endif()
