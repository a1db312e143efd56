# Warnings on the project's own code only; third-party headers come in as SYSTEM.
# SIGHTLINE_WERROR makes them errors (scripts/test turns it on; a packager may leave it off).
function(sightline_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(SIGHTLINE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(SIGHTLINE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's flow analysis under -fsanitize reports false "maybe uninitialized" inside
    # libstdc++'s <regex> and <functional>; the Release build keeps the warning.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# add_library plus its Sightline:: alias, include root and warnings: one call per module.
#   sightline_library(NAME name [TYPE STATIC|OBJECT|INTERFACE] SOURCES ...)
function(sightline_library)
  cmake_parse_arguments(L "" "NAME;TYPE" "SOURCES" ${ARGN})
  if(NOT L_TYPE)
    set(L_TYPE STATIC)
  endif()
  add_library(sightline_${L_NAME} ${L_TYPE} ${L_SOURCES})
  add_library(Sightline::${L_NAME} ALIAS sightline_${L_NAME})
  if(L_TYPE STREQUAL "INTERFACE")
    target_include_directories(sightline_${L_NAME} INTERFACE ${PROJECT_SOURCE_DIR})
  else()
    target_include_directories(sightline_${L_NAME} PUBLIC ${PROJECT_SOURCE_DIR})
    sightline_warnings(sightline_${L_NAME})
  endif()
endfunction()
