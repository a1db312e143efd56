// Picks and rulers as a DICOM SR Measurement Report (TID 1500, Comprehensive 3D SR):
// each pick a measurement group holding a SCOORD3D POINT in the series' Frame of
// Reference (LPS mm) and the picking method and position as its measurement method; each
// ruler a group holding its length in mm (UCUM) inferred from a SCOORD3D POLYLINE of its
// two ends. Patient and study come from an image of the source series, which the report
// names as its evidence (Current Requested Procedure Evidence); the report gets
// new SOP Instance and Series UIDs, so it joins the study as a series of its own.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace pacs {

struct SrPick {
  std::array<double, 3> lps{};  // mm
  std::string method;           // "wysiwyp", "first-hit", ... (picking::methodName)
  std::string position;         // "front" or "centre"
};

struct SrRuler {
  std::array<double, 3> a{}, b{};  // LPS mm
};

struct SrContent {
  std::vector<SrPick> picks;
  std::vector<SrRuler> rulers;
};

// Throws std::runtime_error when the source image cannot be read or has no Study Instance
// or Frame of Reference UID, there is nothing to report, or the file cannot be written.
// Never overwrites `outPath`.
void writeMeasurementReport(const std::string& sourceImage, const SrContent& content, const std::string& outPath);

}  // namespace pacs
