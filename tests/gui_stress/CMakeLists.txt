# GUI stress (issue 8): 5,000 seeded random interactions with the workstation under Xvfb.
find_package(Qt5 REQUIRED COMPONENTS Test)
find_package(GDCM REQUIRED)
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2 RenderingFreeType InteractionStyle GUISupportQt)
sightline_add_test(NAME gui_stress_test LABELS gui TIMEOUT 420
  SOURCES gui_stress_test.cpp ../reliability/broken_corpus.cpp ../reliability/dicom_edit.cpp
  LIBS sightline_ui sightline_phantom gdcmMSFF Qt5::Test)
vtk_module_autoinit(TARGETS gui_stress_test MODULES ${VTK_LIBRARIES})
