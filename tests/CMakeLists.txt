# Test groups (ctest -L LABEL): unit, data (needs ../shared/data), gui (Xvfb), bench-smoke.
add_subdirectory(cli)
add_subdirectory(phantom/test)
if(SIGHTLINE_GUI)
  add_subdirectory(consistency)
  add_subdirectory(gui)
endif()
add_subdirectory(picking)
add_subdirectory(io)
