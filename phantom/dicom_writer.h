// Writes phantom volumes as real DICOM series (one file per slice) with GDCM, and returns
// the ground truth a loader must reproduce: files, geometry exactly as encoded, values.
//
//   Voxels v = voxelize(demoAnatomy(), grid, {});
//   SeriesOptions o;  o.transferSyntax = TransferSyntax::JpegLossless;
//   SeriesTruth truth = writeSeries(v, o, "/tmp/series");
//
// Geometry comes from the core::Grid: its i and j axes become ImageOrientationPatient, slice k
// sits at ImagePositionPatient = world(0, 0, k). A k axis that is not the slice normal is
// written as such (gantry tilt: see withGantryTilt()).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "phantom/voxelize.h"

namespace phantom {

enum class Modality { CT, MR };

enum class TransferSyntax {
  ExplicitLittleEndian,  // 1.2.840.10008.1.2.1
  ImplicitLittleEndian,  // 1.2.840.10008.1.2
  ExplicitBigEndian,     // 1.2.840.10008.1.2.2 (retired, still met in archives)
  RleLossless,           // 1.2.840.10008.1.2.5
  JpegLossless,          // 1.2.840.10008.1.2.4.70 (process 14, selection value 1)
  JpegLsLossless,        // 1.2.840.10008.1.2.4.80
  Jpeg2000Lossless,      // 1.2.840.10008.1.2.4.90
};

// How a Siemens mosaic says how many slices it holds (SeriesOptions::siemensMosaic).
enum class SiemensMosaic {
  None,        // one file per slice (or enhanced multi-frame), no mosaic
  PrivateTag,  // NumberOfImagesInMosaic in (0019,100A) of the "SIEMENS MR HEADER" block only
  CsaHeader,   // NumberOfImagesInMosaic and SliceNormalVector in the CSA Image Header Info only
  Both,        // both, as Siemens scanners write them
};

// How InstanceNumber runs relative to the slices' order along the grid's k axis.
enum class InstanceOrder { Ascending, Reversed, Shuffled };

// How files are named: after their instance number (IM0001.dcm = instance 1), in a
// shuffled order unrelated to the instance numbers, or after their SOP Instance UID.
enum class FileNaming { ByInstance, Shuffled, ByUid };

struct SeriesOptions {
  Modality modality = Modality::CT;
  TransferSyntax transferSyntax = TransferSyntax::ExplicitLittleEndian;
  // Stored value = round((value - intercept) / slope), clamped to what BitsStored and
  // PixelRepresentation can hold. The loader's truth is stored * slope + intercept.
  double rescaleSlope = 1;
  double rescaleIntercept = 0;
  bool signedPixels = true;  // PixelRepresentation 1 (else 0, unsigned)
  int bitsStored = 16;       // 8..16; BitsAllocated is always 16, HighBit = bitsStored - 1
  bool monochrome1 = false;  // PhotometricInterpretation MONOCHROME1 (values unchanged)
  // Sets every bit above HighBit (when bitsStored < 16), as old scanners left overlay bits
  // there; a loader must mask them off. Uncompressed transfer syntaxes only.
  bool setBitsAboveHighBit = false;
  double gantryTiltDeg = 0;  // written to GantryDetectorTilt; geometry comes from the grid
  InstanceOrder instanceOrder = InstanceOrder::Ascending;
  FileNaming fileNaming = FileNaming::ByInstance;
  std::vector<int> missingSlices;  // k indices not written (a gap in the series)
  // One Enhanced CT/MR Image Storage file holding every slice as a frame, in instanceOrder
  // (geometry in the shared and per-frame functional groups) instead of one file per slice.
  bool enhancedMultiFrame = false;
  // One Siemens MR mosaic file holding every slice, as fMRI and DTI EPI series are stored:
  // slice k is tile k of a ceil(sqrt(nz)) x ceil(sqrt(nz)) grid of tiles, row by row, blank
  // tiles after the last; ImageType ends in MOSAIC; SpacingBetweenSlices is the k spacing;
  // the CSA SliceNormalVector (0029,1010) is the k direction, which must be the slice normal
  // or its opposite; ImagePositionPatient is what Siemens writes: the corner of the whole
  // mosaic as if it were one image centred on slice 0. MR only, no missing slices.
  SiemensMosaic siemensMosaic = SiemensMosaic::None;
  uint64_t seed = 1;               // for shuffled orders
  // Identity; empty UIDs are generated. Several series may share a folder and a study.
  std::string studyUid, seriesUid, frameOfReferenceUid;
  std::string seriesDescription = "Sightline phantom";
  int seriesNumber = 1;
  std::string patientName = "Phantom^Sightline";
  std::string patientId = "SIGHTLINE-PHANTOM";
  std::string filePrefix = "IM";      // names are <prefix><4-digit number><extension>
  std::string fileExtension = ".dcm"; // may be empty (many scanners write none)
  // Used by the Phantom overload of writeSeries only (the type is always Float32 there).
  VoxelizeOptions voxelize;
};

struct WrittenFile {
  std::string path;
  int sliceIndex = 0;  // k of the grid; -1 for an enhanced multi-frame or mosaic file
  int instanceNumber = 0;
  std::string sopInstanceUid;
};

// What a correct loader must produce from the written files.
struct SeriesTruth {
  std::string studyUid, seriesUid, frameOfReferenceUid, sopClassUid, transferSyntaxUid;
  std::vector<WrittenFile> files;  // sorted by sliceIndex
  std::vector<int> frameSliceIndices;  // enhanced multi-frame: k of each frame, in file order
  // The geometry as the files encode it (decoded DS values): origin = position of slice 0,
  // i/j directions = ImageOrientationPatient as written (not renormalised), spacing x/y =
  // PixelSpacing columns/rows, k = (position[last] - position[0]) / (slices - 1). For a
  // mosaic: origin = ImagePositionPatient moved to the first tile, k = SpacingBetweenSlices
  // along the unit row x column normal (or its opposite, as SliceNormalVector says).
  core::Grid grid;
  std::vector<Vec3> slicePositionsLps;  // decoded ImagePositionPatient of every k
  double rescaleSlope = 1, rescaleIntercept = 0;  // decoded
  std::vector<int32_t> storedValues;  // the pixel values in the files, x fastest, every k

  double rescaledValue(int64_t index) const {
    return storedValues[index] * rescaleSlope + rescaleIntercept;
  }
};

// Throws std::runtime_error (one line, says what) if the options are invalid, a file
// already exists or cannot be written. Creates outDir if needed; never overwrites.
SeriesTruth writeSeries(const Voxels& voxels, const SeriesOptions& options,
                        const std::string& outDir);
SeriesTruth writeSeries(const Phantom& phantom, const core::Grid& grid, const SeriesOptions& options,
                        const std::string& outDir);

// The same grid as a scanner with its gantry tilted by tiltDeg writes it: the image's
// column direction is rotated about the patient x axis (0, cos t, -sin t) as GE and
// Philips encode it, while slices still step along the table (the k axis is unchanged),
// so k is no longer the slice normal. Pair with SeriesOptions::gantryTiltDeg = tiltDeg.
core::Grid withGantryTilt(const core::Grid& axial, double tiltDeg);

const char* transferSyntaxUid(TransferSyntax syntax);

}  // namespace phantom
