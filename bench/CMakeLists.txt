# Benchmarks report figures (docs/performance.md); bench-smoke tests only check they run.
find_package(benchmark REQUIRED)

# Picking: every method beside the touch-only floor (docs/performance.md, "Picking").
add_executable(bench_pick bench_pick.cpp)
target_link_libraries(bench_pick PRIVATE sightline_picking benchmark::benchmark)
sightline_warnings(bench_pick)
add_test(NAME bench_pick_smoke COMMAND bench_pick --smoke)
set_tests_properties(bench_pick_smoke PROPERTIES LABELS bench-smoke TIMEOUT 120)
