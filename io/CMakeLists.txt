# DICOM folder scanning, series assembly, pixel decoding: ITK + GDCM, never Qt or VTK.
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIOGDCM ITKIONRRD ITKIOMeta ITKIONIFTI)
include(${ITK_USE_FILE})
add_library(sightline_io STATIC
  series.cpp)
target_include_directories(sightline_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_io PRIVATE ${ITK_LIBRARIES})
sightline_warnings(sightline_io)
