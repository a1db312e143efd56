# Tests of the phantom generator (added from tests/CMakeLists.txt, where ctest is enabled;
# the libraries themselves are in the parent folder, added before testing is enabled).
sightline_add_test(NAME phantom_model_test LABELS unit
  SOURCES shapes_test.cpp model_test.cpp
  LIBS Sightline::phantom_model)
sightline_add_test(NAME phantom_dicom_test LABELS unit
  SOURCES dicom_writer_test.cpp dicom_read_back.cpp
  LIBS Sightline::phantom gdcmMSFF)

# dcm2niix as an independent reader of the written series (skips when not installed).
sightline_add_test(NAME phantom_dcm2niix_test LABELS unit
  SOURCES dcm2niix_test.cpp
  LIBS Sightline::phantom)

# Drives the real executable.
sightline_add_test(NAME phantom_cli_demo_test LABELS unit
  SOURCES cli_demo_test.cpp dicom_read_back.cpp
  LIBS Sightline::phantom sightline_test_support gdcmMSFF)

# Speed of voxelizing and writing (figures in docs/performance.md); the smoke test only
# checks that it runs.
add_executable(phantom_bench phantom_bench.cpp)
target_link_libraries(phantom_bench PRIVATE Sightline::phantom benchmark::benchmark)
sightline_warnings(phantom_bench)
add_test(NAME phantom_bench_smoke COMMAND phantom_bench
  --benchmark_filter=BM_Voxelize/64/1/1|BM_WriteSeries/0 --benchmark_min_time=0.01)
set_tests_properties(phantom_bench_smoke PROPERTIES LABELS bench-smoke TIMEOUT 300)
