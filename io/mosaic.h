// Siemens MR mosaics: one stored image holding the N slices of an EPI acquisition as tiles
// (ImageType ...\MOSAIC), the way fMRI and DTI series are stored. Reads the tile count and
// slice direction from Siemens' private elements, places every tile in patient space and
// copies the tiles of a decoded mosaic into the volume's slices. See docs/io.md.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "io/dicom_header.h"
#include "io/pixel_decode.h"

namespace gdcm {
class DataSet;
}

namespace io::detail {

struct MosaicHeader {
  MosaicLayout layout;                  // tiles == 0: not a mosaic, or kept whole (see warning)
  core::Vec3 sliceDirection{0, 0, 1};   // unit step from tile t to tile t + 1
  double sliceSpacingMm = 1;            // SpacingBetweenSlices, else SliceThickness
  std::string warning;                  // for the series' warnings; "" when all is well
};

// `image` is the file's classic frame (ImagePositionPatient of the whole mosaic).
MosaicHeader readMosaicHeader(const gdcm::DataSet& ds, const PixelFormat& px, const FrameHeader& image);

// One frame per tile, frameIndex = tile number. ImagePositionPatient of a mosaic is the
// corner of the whole image as if it were one slice centred on the first tile, so tile 0
// lies (mosaic size - tile size) / 2 pixels further along the rows and columns; tile t is
// t * sliceSpacingMm further along sliceDirection.
std::vector<FrameHeader> mosaicTileFrames(const FrameHeader& image, const MosaicHeader& mosaic);

// The items of element `name` of a CSA header (Siemens' SV10 format), each cut at its first
// NUL and trimmed; empty when the element is absent or the header malformed.
std::vector<std::string> csaItems(const std::string& csa, const std::string& name);

// Copies tiles of a decoded mosaic (`columns` voxels to a row, `voxelBytes` each) into the
// slices of `tiles` (SliceTarget::frame = tile number).
void scatterTiles(const void* mosaic, int columns, const MosaicLayout& layout, size_t voxelBytes,
                  const std::vector<SliceTarget>& tiles);

}  // namespace io::detail
