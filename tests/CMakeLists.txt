# Test groups (ctest -L LABEL): unit, data (needs ../shared/data), gui (Xvfb), bench-smoke, package.
# Helpers the test folders below link (child processes, sightline-cli runs).
add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(phantom)
if(SIGHTLINE_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(picking)
add_subdirectory(segment)
add_subdirectory(reformat)
add_subdirectory(markups)
add_subdirectory(accuracy)
add_subdirectory(io)
if(SIGHTLINE_RENDER)
  add_subdirectory(render)  # after io: it uses io's NIfTI reader
  add_subdirectory(meshio)
endif()
add_subdirectory(reliability)
add_subdirectory(pacs)

# Installing: the installed programs run outside the source tree; the .deb (label package).
if(SIGHTLINE_GUI)
  add_test(NAME install_and_deb
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/check_install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} --deb)
  set_tests_properties(install_and_deb PROPERTIES LABELS package TIMEOUT 300)
endif()

# tests-unit, tests-data, tests-pacs, tests-gui: build one label's tests only (SightlineTesting.cmake).
sightline_label_targets(unit data pacs gui threads)
