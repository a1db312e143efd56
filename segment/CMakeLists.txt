# Segmentation (docs/segment.md): growing what a pick landed on, editing and measuring
# labels, their closed surface; C++ standard library only (reads core and picking types).
sightline_library(NAME segment SOURCES
  label_map.cpp
  grow.cpp
  edit.cpp
  mesh.cpp
  measure.cpp)
target_link_libraries(sightline_segment PUBLIC Sightline::core Sightline::picking)

# The DICOM Segmentation writer and reader (DCMTK's dcmseg), apart so the numerics above stay
# standard-library only.
if(NOT SIGHTLINE_FUZZ)
  sightline_library(NAME segment_dicom SOURCES seg_dicom.cpp)
  target_link_libraries(sightline_segment_dicom PUBLIC Sightline::segment
    PRIVATE DCMTK::dcmseg DCMTK::dcmfg DCMTK::dcmiod DCMTK::dcmdata DCMTK::oflog)
  target_compile_definitions(sightline_segment_dicom PRIVATE SIGHTLINE_SEGMENT_VERSION="${PROJECT_VERSION}")
endif()
