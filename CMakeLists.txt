# Sightline: one project, one target per folder (docs/architecture.md has the module map).
# Dependencies flow app -> ui -> render -> (io, picking) -> core.
cmake_minimum_required(VERSION 3.18)
# C is needed because ITK's CMake config probes HDF5 with a C compiler.
project(Sightline VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "MPR workstation with visibility-based picking (WYSIWYP)")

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

option(BUILD_TESTING "Build the tests and benchmarks" ON)
option(SIGHTLINE_WERROR "Treat warnings in the project's own code as errors (on in scripts/test)" OFF)
option(SIGHTLINE_RENDER "Build the VTK rendering layer (render/), without Qt widgets" ON)
option(SIGHTLINE_GUI "Build the Qt workstation (ui/, sightline, GUI tests); needs SIGHTLINE_RENDER" ON)
option(SIGHTLINE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SIGHTLINE_TSAN "Build with ThreadSanitizer (scripts/test's TSan stage; docs/reliability.md)" OFF)
option(SIGHTLINE_FUZZ "Build libFuzzer targets (needs clang; leaves out ITK, render and GUI)" OFF)
# Where ctest points the tests at the real scanner data (../shared/data/README.md). Only
# the tests get it, through the SIGHTLINE_DATA environment variable; no program holds it.
set(SIGHTLINE_TEST_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Real scanner data for the tests")

if(SIGHTLINE_FUZZ)
  # Debian's ITK headers reject clang ("Unsupported compiler"); the fuzz harnesses need io only.
  set(SIGHTLINE_RENDER OFF)
  set(SIGHTLINE_GUI OFF)
endif()
if(SIGHTLINE_GUI AND NOT SIGHTLINE_RENDER)
  message(FATAL_ERROR "SIGHTLINE_GUI needs SIGHTLINE_RENDER")
endif()

include(GNUInstallDirs)
include(cmake/SightlineWarnings.cmake)

if(SIGHTLINE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# ThreadSanitizer build: our code instrumented, the system libraries not (their reports are
# suppressed by tests/tsan.supp, which names each and why). It excludes ASan and fuzzing.
if(SIGHTLINE_TSAN)
  if(SIGHTLINE_SANITIZE OR SIGHTLINE_FUZZ)
    message(FATAL_ERROR "SIGHTLINE_TSAN cannot be combined with SIGHTLINE_SANITIZE or SIGHTLINE_FUZZ")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# Fuzzing build (clang): every target gets libFuzzer coverage and ASan + UBSan; the
# harnesses in fuzz/ link libFuzzer's main.
if(SIGHTLINE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- Dependencies: each found once, here -------------------------------------------------
find_package(Threads REQUIRED)
find_package(GDCM REQUIRED)
find_package(Qt5 REQUIRED COMPONENTS Core)  # JSON for transfer-function files and sightline-cli
if(NOT SIGHTLINE_FUZZ)
  find_package(Qt5 REQUIRED COMPONENTS Network)  # DICOMweb (pacs/)
  find_package(DCMTK REQUIRED CONFIG)            # DIMSE and DICOM SR (pacs/)
  find_package(ITK REQUIRED COMPONENTS
    ITKCommon ITKIOImageBase ITKIOGDCM ITKIONRRD ITKIOMeta ITKIONIFTI)
  # Include folders and the IO factory registration for the targets that use ITK_LIBRARIES.
  include(${ITK_USE_FILE})
endif()
if(SIGHTLINE_RENDER)
  set(SIGHTLINE_VTK_COMPONENTS
    CommonCore CommonDataModel CommonTransforms ImagingCore InteractionStyle InteractionWidgets
    RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 RenderingAnnotation
    RenderingFreeType RenderingImage IOImage FiltersCore FiltersSources)
  # render/ links these; only ui/ adds VTK's Qt widget.
  list(TRANSFORM SIGHTLINE_VTK_COMPONENTS PREPEND VTK:: OUTPUT_VARIABLE SIGHTLINE_VTK_RENDER_LIBRARIES)
  list(APPEND SIGHTLINE_VTK_COMPONENTS IOGeometry IOXML)  # meshio/'s readers only
  if(SIGHTLINE_GUI)
    list(APPEND SIGHTLINE_VTK_COMPONENTS GUISupportQt)
  endif()
  find_package(VTK REQUIRED COMPONENTS ${SIGHTLINE_VTK_COMPONENTS})
endif()
if(SIGHTLINE_GUI)
  find_package(Qt5 REQUIRED COMPONENTS Widgets)
endif()
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  find_package(ZLIB REQUIRED)
  if(SIGHTLINE_GUI)
    find_package(Qt5 REQUIRED COMPONENTS Test)
  endif()
endif()

# A VTK object factory (OpenGL renderer, volume mapper) is registered in each target that
# creates VTK objects, not inherited through a static library: call this on such targets.
function(sightline_vtk_autoinit target)
  vtk_module_autoinit(TARGETS ${target} MODULES ${SIGHTLINE_VTK_RENDER_LIBRARIES})
endfunction()

# ---- Product modules ---------------------------------------------------------------------
add_subdirectory(core)
add_subdirectory(picking)
add_subdirectory(segment)
add_subdirectory(reformat)
add_subdirectory(io)
add_subdirectory(phantom)
add_subdirectory(pacs)
if(NOT SIGHTLINE_FUZZ)
  add_subdirectory(accuracy)
  if(SIGHTLINE_RENDER)
    add_subdirectory(render)
    add_subdirectory(meshio)
  endif()
  add_subdirectory(markups)
  add_subdirectory(ui)
  add_subdirectory(app)
  include(cmake/SightlineInstall.cmake)
endif()
if(SIGHTLINE_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- Tests and benchmarks ----------------------------------------------------------------
if(BUILD_TESTING AND NOT SIGHTLINE_FUZZ)
  include(cmake/SightlineTesting.cmake)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
