// Decodes stored DICOM pixels straight into the volume buffer, applying bit masking, sign
// extension and rescale slope/intercept in place. MONOCHROME1 values are not inverted: the
// rescaled value is the physical quantity; only its display is inverted (see docs/io.md).
#pragma once
#include <cstdint>
#include <vector>

#include "io/dicom_header.h"
#include "io/volume.h"

namespace io::detail {

// Int16 when every frame's rescale is integral and maps the whole stored range into
// int16; Float32 otherwise.
VoxelType chooseVoxelType(const std::vector<DicomFileHeader>& files);

struct SliceTarget {
  int frame = 0;         // frame inside the file
  void* slice = nullptr;  // first voxel of its k slice in the volume buffer
};

// Starts what decoding `files` on `threads` threads needs before those threads start: the
// decoder child processes for compressed files (io/isolated_decode.h says why then).
void prepareDecoding(const std::vector<DicomFileHeader>& files, size_t threads);

// Decodes the listed frames of one file. Uncompressed little-endian pixels are read with
// pread straight into the target slice; anything else goes through GDCM's codecs, run in a
// child process (io/isolated_decode.h).
// Throws io::Error naming the file when pixels are truncated, inconsistent or undecodable.
void decodeFrames(const DicomFileHeader& file, const std::vector<SliceTarget>& targets, VoxelType type);

}  // namespace io::detail
