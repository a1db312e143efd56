// A DICOM SR Measurement Report (TID 1500), ours or another viewer's, read back as plain
// measurements in the series' patient coordinates (LPS mm), after checking that it belongs
// to that series' patient, study and Frame of Reference (docs/pacs.md, "Reading
// measurement reports").
//
// Coordinates are taken from two kinds of content item:
// - SCOORD3D (Sightline's own picks and rulers, other 3D viewers): already LPS mm, in the
//   Frame of Reference the item names, which must be the series';
// - SCOORD SELECTED FROM an IMAGE (OHIF/Cornerstone and most 2D viewers): image
//   coordinates (column, row) on the referenced image (and frame), whose (0,0) is the
//   top-left corner of the top-left pixel, mapped through that image's geometry:
//     LPS = IPP + (column - 0.5) * columnSpacing * rowDirection
//               + (row - 0.5)    * rowSpacing    * columnDirection
//   (PixelSpacing is [row spacing, column spacing]; the row direction is the first half of
//   ImageOrientationPatient). The image must be one of the series' files.
// A NUM (Length, Angle, ...) INFERRED FROM such an item gives the measurement its stated
// value; an item that no NUM infers from is a measurement of its own (a pick).
#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace pacs {

// Refusals and unreadable input: one line naming the file or both values that disagree.
// The strings quoted in it come from files: escape it before a terminal shows it.
class SrReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SrMeasurement {
  // "point", "ruler" (2 points), "angle" (3 points, the vertex in the middle), "polyline"
  // (open, other counts), "polygon" (closed), "points" (MULTIPOINT), "circle" (centre and a
  // point on it), "ellipse" (the two axes' ends), "ellipsoid" (the three axes' ends).
  std::string type;
  std::string label;    // the measurement group's Tracking Identifier, else `concept`
  std::string concept;  // the NUM's concept name (e.g. "Length"), else the SCOORD's
  std::vector<std::array<double, 3>> pointsLps;
  // What the report states (a NUM), else for rulers and angles what the points measure
  // (`valueFromPoints`), else none (`hasValue` false, value NaN, unit empty).
  bool hasValue = false;
  bool valueFromPoints = false;
  double value = 0;
  std::string unit;  // the NUM's unit code (UCUM: "mm", "deg", "mm2"); "mm"/"deg" from points
  // Where the coordinates came from: a 2D SCOORD's image and frame (frame 0: none given),
  // else empty (a SCOORD3D in frameOfReferenceUid).
  std::string imageSopInstanceUid;
  int imageFrame = 0;
};

// The patient, study and Frame of Reference of the series the report is checked against,
// from the first of its files (every file read in full is checked to agree).
struct SrSeriesIdentity {
  std::string patientId, patientName, studyUid, seriesUid, frameOfReferenceUid;
};

struct MeasurementReport {
  std::string sopInstanceUid, seriesUid;  // the report's own
  std::string patientId, patientName, studyUid;
  SrSeriesIdentity series;  // the images it was read against
  std::vector<SrMeasurement> measurements;  // in document order
};

// Reads the report at srPath against the image series whose DICOM files are seriesFiles
// (one series, e.g. io::SeriesInfo::files). Only headers are read: the first file's for the
// series' identity and, for 2D coordinates, the referenced images' (found by the SOP
// Instance UID in each file's meta group, then confirmed from its data set).
// Throws SrReadError when the report cannot be read or is not a structured report, when its
// patient ID (or name, where both carry one) or study is not the series', when a SCOORD3D
// is in another Frame of Reference, when a 2D SCOORD's image is not among seriesFiles or its
// geometry is missing, and when it holds no coordinates at all.
MeasurementReport readMeasurementReport(const std::string& srPath, const std::vector<std::string>& seriesFiles);

// The Series Instance UIDs the report names in its evidence (Current Requested Procedure
// Evidence and Pertinent Other Evidence), in order, without repeats; empty when it names
// none. Lets a caller choose among several series in a folder, or which series to open
// the report with (Sightline's own reports name the series they were made on).
std::vector<std::string> reportEvidenceSeries(const std::string& srPath);

}  // namespace pacs
