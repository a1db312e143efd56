# sightline_add_test(NAME name LABELS unit|data|gui|bench-smoke SOURCES ... LIBS ...
#                    [TIMEOUT s] [ARGS ...] [ENVIRONMENT VAR=value] [SUFFIX s FILTER f])
# One GoogleTest executable per call; each of its tests becomes a ctest test of its own
# (discovered when ctest runs), so a GTEST_SKIP is reported as skipped, not passed.
# Tests of one executable never run at the same time (they may share scratch folders);
# different executables do. ctest gives every test the real scanner data folder as the
# SIGHTLINE_DATA environment variable (tests/support/test_data.h), as a user gives it to
# sightline-cli study; no test or program has the path compiled in.
include(GoogleTest)

function(sightline_discover_tests target)
  cmake_parse_arguments(T "" "TIMEOUT;SUFFIX;FILTER" "LABELS;ARGS;ENVIRONMENT" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set(extra)
  if(T_SUFFIX)
    list(APPEND extra TEST_SUFFIX ${T_SUFFIX})
  endif()
  if(T_FILTER)
    list(APPEND extra TEST_FILTER ${T_FILTER})
  endif()
  if(T_ARGS)
    list(APPEND extra EXTRA_ARGS ${T_ARGS})
  endif()
  gtest_discover_tests(${target} ${extra}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 60
    TEST_LIST ${target}${T_SUFFIX}_TESTS
    PROPERTIES TIMEOUT ${T_TIMEOUT} RESOURCE_LOCK ${target})
  # gtest_discover_tests splits list-valued properties (two labels, two variables), so
  # those are set by a script ctest runs after it has listed the tests.
  set(props "${CMAKE_CURRENT_BINARY_DIR}/${target}${T_SUFFIX}_properties.cmake")
  file(WRITE "${props}" "if(${target}${T_SUFFIX}_TESTS)\n  set_tests_properties(\${${target}${T_SUFFIX}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\n")
  file(APPEND "${props}" "  set_tests_properties(\${${target}${T_SUFFIX}_TESTS} PROPERTIES ENVIRONMENT \"SIGHTLINE_DATA=${SIGHTLINE_TEST_DATA};${T_ENVIRONMENT}\")\n")
  file(APPEND "${props}" "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${props}")
endfunction()

function(sightline_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "LABELS;SOURCES;LIBS;ARGS;ENVIRONMENT" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE SIGHTLINE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  sightline_warnings(${T_NAME})
  sightline_discover_tests(${T_NAME} LABELS ${T_LABELS} TIMEOUT ${T_TIMEOUT} ARGS ${T_ARGS}
    ENVIRONMENT ${T_ENVIRONMENT})
  foreach(label IN LISTS T_LABELS)
    set_property(GLOBAL APPEND PROPERTY SIGHTLINE_TESTS_LABELLED_${label} ${T_NAME})
  endforeach()
endfunction()

# One target per label, tests-<label>, that builds that label's test executables and the
# programs they run (sightline-cli and its lean programs), nothing else: a stage that runs one
# label builds only it (scripts/test's ThreadSanitizer stage). Called once, after every test.
function(sightline_label_targets)
  foreach(label IN LISTS ARGN)
    get_property(targets GLOBAL PROPERTY SIGHTLINE_TESTS_LABELLED_${label})
    add_custom_target(tests-${label})
    if(targets)
      add_dependencies(tests-${label} ${targets} sightline-cli)
    endif()
  endforeach()
endfunction()
