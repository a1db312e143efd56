# core: grid geometry against hand-computed values, voxel type helpers, and the DICOM tag
# table against GDCM's data dictionary, the weak-keyed cache against its objects' lifetimes (GDCM only in the test: core itself is std only).
sightline_add_test(NAME core_tests LABELS unit TIMEOUT 60
  SOURCES
    grid_test.cpp
    dicom_tags_test.cpp
    weak_keyed_cache_test.cpp
  LIBS Sightline::core gdcmDICT gdcmCommon)
