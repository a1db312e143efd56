# Shared test helpers: child processes without a shell (process_runner), sightline-cli runs
# on top of it (cli_run), whole files as strings (file_text). Linking this builds
# sightline-cli first.
add_library(sightline_test_support STATIC file_text.cpp process_runner.cpp cli_run.cpp
  terminal_check.cpp)  # what a terminal may be shown (issue 25)
target_include_directories(sightline_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_test_support PUBLIC GTest::gtest)
target_compile_definitions(sightline_test_support PRIVATE SIGHTLINE_CLI="$<TARGET_FILE:sightline-cli>")
sightline_warnings(sightline_test_support)
add_dependencies(sightline_test_support sightline-cli)

# The GUI test binaries' QApplication (gui_app.h).
if(SIGHTLINE_GUI)
  add_library(sightline_test_gui STATIC gui_app.cpp)
  target_include_directories(sightline_test_gui PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(sightline_test_gui PUBLIC GTest::gtest Qt5::Widgets VTK::GUISupportQt)
  sightline_warnings(sightline_test_gui)
endif()
