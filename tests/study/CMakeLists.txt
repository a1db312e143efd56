# The pick study (issue 7): cases with analytic truth, and their evaluation. The real
# volumes load through sightline_io; everything else is std-only.
add_library(sightline_study STATIC
  truth.cpp
  case_builder.cpp
  cases_synthetic.cpp
  cases_anatomy.cpp
  cases_real.cpp
  cases.cpp
  evaluation.cpp)
target_include_directories(sightline_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_study PUBLIC sightline_picking sightline_phantom_model PRIVATE sightline_io)
sightline_warnings(sightline_study)

add_subdirectory(test)
