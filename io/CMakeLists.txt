# DICOM folder scanning, series assembly, pixel decoding: GDCM (and ITK for single-file
# volumes), never Qt or VTK. The DICOM part is compiled once; sightline_io adds the ITK
# volume files, sightline_io_dicom (the fuzz build, where ITK cannot compile) a stand-in.
add_library(sightline_io_objects OBJECT
  dicom_header.cpp          # one file's header, up to PixelData
  dicom_preflight.cpp       # structural checks before GDCM (whose asserts abort) parses a file
  dicom_values.cpp          # typed accessors for GDCM data sets
  enhanced_frames.cpp       # per-frame functional groups of enhanced multi-frame images
  file_walk.cpp             # recursive listing, symlink-loop safe
  isolated_decode.cpp       # codecs in a child process, so their aborts cannot kill ours
  mosaic.cpp                # Siemens mosaics: tile count, tile positions, tile copy
  nrrd_writer.cpp           # float images with LPS geometry as NRRD
  parallel_for.cpp          # all-core work with progress and cancellation
  pixel_decode.cpp          # stored pixels -> rescaled int16/float, in place
  read_only_file.cpp        # an open file read with pread, closed on every path
  rle_decode.cpp            # RLE Lossless in process (GDCM's codec is slow)
  raw_volume_header.cpp     # Inviwo .dat and Voreen .vvd headers
  series.cpp                # scanFolder, loadSeries
  thumbnail.cpp             # a series browser's preview of the middle slice
  series_grouping.cpp       # SeriesInstanceUID grouping and splitting
  slice_geometry.cpp        # sorting, spacing, tilt, 4D, uneven gaps
  voxel_allocator.cpp)      # huge-page-backed voxel buffers
target_include_directories(sightline_io_objects PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_io_objects PUBLIC Sightline::core gdcmMSFF Threads::Threads)
sightline_warnings(sightline_io_objects)

if(SIGHTLINE_FUZZ)
  sightline_library(NAME io_dicom SOURCES $<TARGET_OBJECTS:sightline_io_objects> volume_files_absent.cpp)
  target_link_libraries(sightline_io_dicom PUBLIC Sightline::core PRIVATE gdcmMSFF Threads::Threads)
else()
  sightline_library(NAME io SOURCES $<TARGET_OBJECTS:sightline_io_objects>
    volume_file.cpp)        # NRRD / MetaImage / NIfTI via ITK, raw volumes
  target_link_libraries(sightline_io PUBLIC Sightline::core PRIVATE ${ITK_LIBRARIES} gdcmMSFF Threads::Threads)
endif()
