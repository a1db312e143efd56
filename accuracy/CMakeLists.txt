# The pick accuracy study (`sightline-cli study`, docs/accuracy.md): cases with analytic
# truth, and their evaluation. The real volumes load through io; everything else is std-only.
sightline_library(NAME accuracy SOURCES
  truth.cpp
  case_builder.cpp
  cases_synthetic.cpp
  cases_anatomy.cpp
  cases_real.cpp
  cases.cpp
  evaluation.cpp)
target_link_libraries(sightline_accuracy PUBLIC Sightline::picking Sightline::phantom_model PRIVATE Sightline::io)
