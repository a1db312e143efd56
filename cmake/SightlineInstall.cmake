# `cmake --install build --prefix P` and `cpack -G DEB` (run in the build folder): the two
# programs, their docs, a desktop entry and an icon. sightline-cli's lean programs go under
# libexec/sightline/, off PATH, where the dispatcher looks for them (app/CMakeLists.txt). The programs hold no source-tree path:
# sightline-cli study finds real volumes through --data or SIGHTLINE_DATA at run time.
install(TARGETS sightline-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sightline-pacs sightline-info sightline-imaging
  RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/sightline)
if(SIGHTLINE_GUI)
  install(TARGETS sightline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/sightline.desktop
    DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/sightline.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/sightline)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/sightline)

set(CPACK_PACKAGE_NAME sightline)
set(CPACK_PACKAGE_VENDOR "Sightline")
set(CPACK_PACKAGE_CONTACT "Sightline engineers <sightline@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY sightline)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Depends come from the shared libraries the programs link (dpkg-shlibdeps).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_GENERATOR DEB)
include(CPack)
