# GUI stress (issue 8): 5,000 seeded random interactions with the workstation under Xvfb.
sightline_add_test(NAME gui_stress_test LABELS gui TIMEOUT 420
  SOURCES gui_stress_test.cpp ../reliability/broken_corpus.cpp ../reliability/dicom_edit.cpp
  LIBS Sightline::ui Sightline::phantom gdcmMSFF Qt5::Test)
sightline_vtk_autoinit(gui_stress_test)
