# DICOM folder scanning, series assembly, pixel decoding: ITK + GDCM, never Qt or VTK.
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIOGDCM ITKIONRRD ITKIOMeta ITKIONIFTI)
include(${ITK_USE_FILE})
find_package(GDCM REQUIRED)
find_package(Threads REQUIRED)
add_library(sightline_io STATIC
  dicom_header.cpp          # one file's header, up to PixelData
  dicom_preflight.cpp       # structural checks before GDCM (whose asserts abort) parses a file
  dicom_values.cpp          # typed accessors for GDCM data sets
  enhanced_frames.cpp       # per-frame functional groups of enhanced multi-frame images
  file_walk.cpp             # recursive listing, symlink-loop safe
  isolated_decode.cpp       # codecs in a child process, so their aborts cannot kill ours
  mosaic.cpp                # Siemens mosaics: tile count, tile positions, tile copy
  parallel_for.cpp          # all-core work with progress and cancellation
  pixel_decode.cpp          # stored pixels -> rescaled int16/float, in place
  raw_volume_header.cpp     # Inviwo .dat and Voreen .vvd headers
  series.cpp                # scanFolder, loadSeries
  series_grouping.cpp       # SeriesInstanceUID grouping and splitting
  slice_geometry.cpp        # sorting, spacing, tilt, 4D, uneven gaps
  volume_file.cpp           # NRRD / MetaImage / NIfTI via ITK, raw volumes
  voxel_allocator.cpp)      # huge-page-backed voxel buffers
target_include_directories(sightline_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_io PRIVATE ${ITK_LIBRARIES} gdcmMSFF Threads::Threads)
sightline_warnings(sightline_io)
