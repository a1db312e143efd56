// Minimal readers for the headers of raw visualization volumes. Supported: Inviwo .dat
// (ObjectFileName, Resolution, Format UCHAR/USHORT, optional SliceThickness) and Voreen .vvd
// (RawData filename/format uint8|uint16/x/y/z, Offset and Spacing meta items).
#pragma once
#include <array>
#include <string>

namespace io::detail {

struct RawVolumeHeader {
  std::string rawPath;  // resolved next to the header
  std::array<int64_t, 3> dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1}, origin{0, 0, 0};
  int bytesPerVoxel = 1;  // 1 = uint8, 2 = uint16 (little endian)
};

// Throws io::Error with a one-line reason when the header is not understood.
RawVolumeHeader readRawVolumeHeader(const std::string& headerPath);

}  // namespace io::detail
