// What the loader needs from one DICOM file's header, read without touching pixel data.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "io/study_identity.h"

namespace io::detail {

// One 2D frame: a classic file holds one, an enhanced multi-frame file many.
struct FrameHeader {
  int frameIndex = 0;                      // position of the frame inside its file
  core::Vec3 positionLps{0, 0, 0};  // ImagePositionPatient (centre of the first voxel)
  std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};  // row and column direction cosines
  bool hasGeometry = false;
  std::array<double, 2> pixelSpacingMm{1, 1};  // between rows (y), between columns (x)
  bool pixelSpacingInvalid = false;  // present but not positive and finite: 1 mm assumed
  double slope = 1, intercept = 0;
  int temporalIndex = 0;  // orders several volumes at the same position (4D)
  std::string kindKey;    // what makes frames of one UID different images (echo, frame type)
};

// How stored pixels are laid out in the file.
struct PixelFormat {
  int rows = 0, columns = 0, samplesPerPixel = 1;
  int bitsAllocated = 0, bitsStored = 0;
  bool isSigned = false, monochrome1 = false;
  std::string transferSyntaxUid;
  bool nativeLittleEndian = false;  // uncompressed little endian: frames can be read in place
  uint64_t pixelDataOffset = 0;     // file offset of the first pixel byte (native only)
  uint64_t pixelDataBytes = 0;      // value length of PixelData (native only)
  uint64_t encapsulatedOffset = 0;  // file offset of the first item of encapsulated PixelData
  int64_t numberOfFrames = 1;
  uint64_t frameBytes() const {
    return uint64_t(rows) * uint64_t(columns) * uint64_t(samplesPerPixel) * uint64_t(bitsAllocated / 8);
  }
};

// A Siemens mosaic (io/mosaic.h): `tiles` slices of tileColumns x tileRows voxels, stored
// tilesPerRow to a row of the image, row after row. tiles == 0: not a mosaic.
struct MosaicLayout {
  int tiles = 0, tilesPerRow = 0, tileColumns = 0, tileRows = 0;
};

struct DicomFileHeader {
  std::string path;
  std::string seriesUid, description, modality, sopClassUid;
  StudyIdentity identity = {};
  bool localizer = false;  // ImageType says LOCALIZER: a scout, not a diagnostic volume
  int instanceNumber = 0, acquisitionNumber = 0;
  bool enhanced = false;
  PixelFormat pixels;
  std::vector<FrameHeader> frames;  // of a mosaic: one per tile (frameIndex = tile number)
  MosaicLayout mosaic;
  std::string mosaicWarning;  // a mosaic that cannot be split, or lacks its slice spacing
  // Size of one slice of the volume: a tile of a mosaic, else the stored image.
  int sliceColumns() const { return mosaic.tiles > 0 ? mosaic.tileColumns : pixels.columns; }
  int sliceRows() const { return mosaic.tiles > 0 ? mosaic.tileRows : pixels.rows; }
};

enum class HeaderStatus { Image, NotImage, NotDicom };

// Parses the header of `path` up to PixelData. Image: `out` is filled. NotImage: a DICOM
// object without pixels (structured report, DICOMDIR, presentation state). NotDicom: anything
// else. `why` gets a reason for warnings.
HeaderStatus readDicomHeader(const std::string& path, DicomFileHeader& out, std::string& why);

}  // namespace io::detail
