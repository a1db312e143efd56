# Sightline: one project, one target per folder. Dependencies flow app -> ui -> (io, picking).
cmake_minimum_required(VERSION 3.18)
# C is needed because ITK's CMake config probes HDF5 with a C compiler.
project(Sightline VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache only speeds up rebuilds; the build does not depend on it.
find_program(SIGHTLINE_CCACHE ccache)
if(SIGHTLINE_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SIGHTLINE_CCACHE})
endif()

option(SIGHTLINE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SIGHTLINE_GUI "Build the Qt/VTK workstation (ui/, sightline, GUI tests)" ON)
option(SIGHTLINE_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(cmake/SightlineWarnings.cmake)
include(cmake/SightlineTesting.cmake)

if(SIGHTLINE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Fuzzing build (clang): every target gets libFuzzer coverage and ASan + UBSan; the
# harnesses in fuzz/ link libFuzzer's main.
if(SIGHTLINE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the real scanner data lives (see ../shared/data/README.md); tests skip when absent.
set(SIGHTLINE_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Real test data folder")

add_subdirectory(picking)
add_subdirectory(io)
add_subdirectory(tests/phantom)
# Always: ui/ holds the transfer-function file library the CLI links; the rest needs SIGHTLINE_GUI.
add_subdirectory(ui)
add_subdirectory(app)
if(SIGHTLINE_FUZZ)
  add_subdirectory(fuzz)
endif()

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
