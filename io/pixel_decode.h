// Decodes stored DICOM pixels straight into the volume buffer, applying bit masking, sign
// extension and rescale slope/intercept in place. MONOCHROME1 values are not inverted: the
// rescaled value is the physical quantity; only its display is inverted (see docs/io.md).
#pragma once
#include <cstdint>
#include <vector>

#include "io/dicom_header.h"
#include "io/volume.h"

namespace io::detail {

// How stored values become voxels. Int16: voxel = stored * m + b in integers (exact), with
// (m, b) = (1, offset) when every frame shares one rescale, which `rescale` then carries (the
// offset is -32768 for unsigned 16-bit data, else 0), or each frame's own integral rescale
// (rescale identity). Float32: voxel = stored * slope + intercept of its frame.
struct VoxelEncoding {
  VoxelType type = VoxelType::Int16;
  Rescale rescale;
  bool perFrameRescale = false;  // Int16 only: apply each frame's integral rescale
  int offset = 0;                // Int16 with one shared rescale
};

// 16 bits whenever the data allows: one rescale shared by every frame (a positive slope, the
// stored range moved into int16 when unsigned), or integral per-frame rescales mapping the
// stored range into int16; float otherwise (frames whose rescales differ otherwise, BitsStored
// above 16). `blended`: the slices are interpolated afterwards (uneven gaps), and an int16
// blend rounds, so int16 only where it holds the values themselves (integral rescales).
VoxelEncoding chooseEncoding(const std::vector<DicomFileHeader>& files, bool blended = false);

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
void decodeFrames(const DicomFileHeader& file, const std::vector<SliceTarget>& targets, const VoxelEncoding& encoding);

}  // namespace io::detail
