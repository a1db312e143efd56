# sightline_add_test(NAME name LABELS unit|data|gui|bench-smoke SOURCES ... LIBS ... [TIMEOUT s])
# One GoogleTest executable per call, registered with ctest under the given labels.
# Tests find real scanner data through SIGHTLINE_SHARED_DATA and skip when it is absent.
find_package(GTest REQUIRED)
function(sightline_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "LABELS;SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    SIGHTLINE_SHARED_DATA="${SIGHTLINE_SHARED_DATA}"
    SIGHTLINE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  sightline_warnings(${T_NAME})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} ${T_ARGS})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()
