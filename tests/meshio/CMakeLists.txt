# Mesh files (STL/OBJ/PLY/VTP, the SPACE=RAS flip, bad files) and pick --mesh end to end.
sightline_add_test(NAME meshio_pick_tests LABELS unit TIMEOUT 120
  SOURCES mesh_file_test.cpp
  LIBS Sightline::meshio Sightline::phantom_model sightline_test_support VTK::IOXML VTK::CommonDataModel)
