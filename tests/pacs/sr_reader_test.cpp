// Measurement reports read back (pacs/sr_reader, `sightline-cli sr`), whoever wrote them.
// The series are real DICOM written by the phantom generator (GDCM) with an oblique
// orientation and anisotropic pixels (0.7 mm between columns, 1.3 mm between rows), so a
// swapped axis or spacing, or a half-pixel slip, moves points by far more than the 1e-4 mm
// allowed. The reports are written here with DCMTK's DSRDocument API, independently of the
// reader: the OHIF/Cornerstone form (TID 1500 groups, a NUM INFERRED FROM a SCOORD that is
// SELECTED FROM an IMAGE, classic and enhanced multi-frame), another viewer's SCOORD3D, and
// Sightline's own pacs::writeMeasurementReport. The truth is computed here from the written
// geometry: the corner convention (0,0) = top-left corner of the top-left pixel, pixel
// centres on the writer's voxel centres, lengths and angles from how the points were built.
#include <gtest/gtest.h>

#include <dcmtk/config/osconfig.h>  // must come first
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmsr/dsrdoc.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <unistd.h>

#include "markups/markups_file.h"
#include "pacs/sr_reader.h"
#include "pacs/sr_writer.h"
#include "phantom/dicom_writer.h"
#include "tests/support/cli_run.h"

namespace {

namespace fs = std::filesystem;
using T = DSRTypes;
using Lps = std::array<double, 3>;
using testsupport::exitedInTime;
using testsupport::ProcessResult;
using testsupport::runCli;

constexpr double kTolMm = 1e-4;
const char kDsrdump[] = "/usr/bin/dsrdump";

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(SIGHTLINE_BINARY_DIR) / "sr-reader-scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

Lps lps(core::Vec3 v) { return {v.x, v.y, v.z}; }

// An oblique orthonormal frame: the identity turned 25 degrees about (1, 2, 3).
core::Mat3 obliqueDirection() {
  const core::Vec3 a = core::normalized({1, 2, 3});
  const double t = 25 * M_PI / 180, c = std::cos(t), s = std::sin(t);
  core::Mat3 r{};
  const double ax[3] = {a.x, a.y, a.z};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double v = (1 - c) * ax[i] * ax[j] + (i == j ? c : 0);
      if (i != j) {
        const int k = 3 - i - j;
        const double sign = ((i + 1) % 3 == j) ? -1 : 1;  // the cross-product matrix of a
        v += sign * s * ax[k];
      }
      r[size_t(3 * i + j)] = v;
    }
  }
  return r;
}

struct Series {
  std::string dir;
  phantom::SeriesTruth truth;
};

// A 20 x 14 x 5 series, oblique, 0.7 mm columns, 1.3 mm rows, 2.5 mm slices.
Series writeSeries(const std::string& name, bool enhanced = false, const std::string& studyUid = "") {
  phantom::Voxels v;
  v.grid.dims = {20, 14, 5};
  v.grid.spacingMm = {0.7, 1.3, 2.5};
  v.grid.originLps = {-31.25, 12.5, 40.75};
  v.grid.direction = obliqueDirection();
  v.int16Voxels.resize(size_t(v.grid.voxelCount()));
  for (size_t n = 0; n < v.int16Voxels.size(); ++n) v.int16Voxels[n] = int16_t(n % 97);
  phantom::SeriesOptions o;
  o.patientId = "SR-READ-1";
  o.patientName = "Reader^Sr";
  o.studyUid = studyUid;  // empty: a new study
  o.enhancedMultiFrame = enhanced;
  o.fileNaming = phantom::FileNaming::Shuffled;
  Series s;
  s.dir = scratch(name);
  s.truth = phantom::writeSeries(v, o, s.dir);
  return s;
}

// The truth of the corner convention, from the written geometry: (column, row) on slice k.
Lps imagePointLps(const phantom::SeriesTruth& t, int k, double column, double row) {
  const core::Vec3 rowDir = core::column(t.grid.direction, 0), colDir = core::column(t.grid.direction, 1);
  return lps(t.slicePositionsLps[size_t(k)] + ((column - 0.5) * t.grid.spacingMm.x) * rowDir +
             ((row - 0.5) * t.grid.spacingMm.y) * colDir);
}

// ---- an independent report writer (DCMTK's DSRDocument API) ----

struct Num {
  const char* code;
  const char* scheme;
  const char* meaning;
  double value;
  const char* unit;
};
const Num kLengthNum{"410668003", "SCT", "Length", 0, "mm"};
const Num kAngleNum{"1483009", "SCT", "Angle", 0, "deg"};

struct Shape {
  std::string trackingId;
  std::optional<Num> num;            // the NUM INFERRED FROM the coordinates
  bool threeD = false;
  T::E_GraphicType graphic = T::GT_Polyline;
  T::E_GraphicType3D graphic3d = T::GT3_Polyline;
  std::vector<std::array<float, 3>> points;  // 2D: (column, row, -)
  std::string imageUid, imageClassUid;       // 2D: SELECTED FROM this image
  int frame = 0;                             // its Referenced Frame Number (0: none)
  std::string frameOfReference;              // 3D
  bool sameGroup = false;  // in the previous shape's measurement group (a bidirectional)
};

struct Identity {
  std::string patientId, patientName, studyUid;
  std::vector<std::pair<std::string, phantom::WrittenFile>> evidence;  // (series UID, image)
};

Identity identityOf(const Series& s) { return {"SR-READ-1", "Reader^Sr", s.truth.studyUid, {}}; }

void check(const OFCondition& c, const char* what) { ASSERT_TRUE(c.good()) << what << ": " << c.text(); }

// TID 1500 as OHIF's dcmjs writes it: root, language, observer, procedure, Imaging
// Measurements holding one Measurement Group (tracking identifier and UID) per shape.
void writeReport(const std::string& path, const Identity& id, const std::vector<Shape>& shapes) {
  bool any3d = false;
  for (const Shape& s : shapes) any3d |= s.threeD;
  DSRDocument doc(any3d ? T::DT_Comprehensive3DSR : T::DT_ComprehensiveSR);
  check(doc.createNewSeriesInStudy(id.studyUid.c_str()), "study");
  check(doc.setPatientID(id.patientId.c_str(), OFFalse), "patient ID");
  check(doc.setPatientName(id.patientName.c_str(), OFFalse), "patient name");
  for (const auto& [series, image] : id.evidence) {
    check(doc.getCurrentRequestedProcedureEvidence().addItem(id.studyUid.c_str(), series.c_str(),
                                                             UID_CTImageStorage, image.sopInstanceUid.c_str()),
          "evidence");
  }
  DSRDocumentTree& tree = doc.getTree();
  auto child = [&](T::E_RelationshipType r, T::E_ValueType v, const DSRCodedEntryValue& c) -> DSRContentItem& {
    EXPECT_TRUE(tree.addChildContentItem(r, v, c).good());
    return tree.getCurrentContentItem();
  };
  auto sibling = [&](T::E_RelationshipType r, T::E_ValueType v, const DSRCodedEntryValue& c) -> DSRContentItem& {
    EXPECT_TRUE(tree.addContentItem(r, v, c).good());
    return tree.getCurrentContentItem();
  };
  check(tree.addContentItem(T::RT_isRoot, T::VT_Container, DSRCodedEntryValue("126000", "DCM", "Imaging Measurement Report")),
        "root");
  tree.getCurrentContentItem().setTemplateIdentification("1500", "DCMR");
  child(T::RT_hasConceptMod, T::VT_Code, DSRCodedEntryValue("121049", "DCM", "Language of Content Item and Descendants"))
      .setCodeValue(DSRCodedEntryValue("en-US", "RFC5646", "English (United States)"));
  sibling(T::RT_hasObsContext, T::VT_Code, DSRCodedEntryValue("121005", "DCM", "Observer Type"))
      .setCodeValue(DSRCodedEntryValue("121006", "DCM", "Person"));
  sibling(T::RT_hasObsContext, T::VT_PName, DSRCodedEntryValue("121008", "DCM", "Person Observer Name"))
      .setStringValue("Other^Reader", OFFalse);
  sibling(T::RT_contains, T::VT_Container, DSRCodedEntryValue("126010", "DCM", "Imaging Measurements"));
  bool first = true;
  for (const Shape& s : shapes) {
    if (!s.sameGroup || first) {
      if (!first) tree.goUp();  // out of the previous group
      const DSRCodedEntryValue group("125007", "DCM", "Measurement Group");
      if (first) child(T::RT_contains, T::VT_Container, group);
      else sibling(T::RT_contains, T::VT_Container, group);
      first = false;
      child(T::RT_hasObsContext, T::VT_Text, DSRCodedEntryValue("112039", "DCM", "Tracking Identifier"))
          .setStringValue(s.trackingId.c_str(), OFFalse);
      char uid[100];
      sibling(T::RT_hasObsContext, T::VT_UIDRef, DSRCodedEntryValue("112040", "DCM", "Tracking Unique Identifier"))
          .setStringValue(dcmGenerateUniqueIdentifier(uid), OFFalse);
    }
    const T::E_ValueType coordType = s.threeD ? T::VT_SCoord3D : T::VT_SCoord;
    const DSRCodedEntryValue region("111030", "DCM", "Image Region");
    DSRContentItem* coords;
    if (s.num) {
      char value[64];
      std::snprintf(value, sizeof value, "%.6f", s.num->value);
      sibling(T::RT_contains, T::VT_Num, DSRCodedEntryValue(s.num->code, s.num->scheme, s.num->meaning))
          .setNumericValue(DSRNumericMeasurementValue(value, DSRCodedEntryValue(s.num->unit, "UCUM", s.num->unit)), OFFalse);
      coords = &child(T::RT_inferredFrom, coordType, region);
    } else {
      coords = &sibling(T::RT_contains, coordType, region);
    }
    if (s.threeD) {
      DSRSpatialCoordinates3DValue v(s.graphic3d);
      for (const auto& p : s.points) v.getGraphicDataList().addItem(p[0], p[1], p[2]);
      v.setFrameOfReferenceUID(s.frameOfReference.c_str(), OFFalse);
      check(coords->setSpatialCoordinates3D(v, OFFalse), "SCOORD3D");
    } else {
      DSRSpatialCoordinatesValue v(s.graphic);
      for (const auto& p : s.points) v.getGraphicDataList().addItem(p[0], p[1]);
      check(coords->setSpatialCoordinates(v, OFFalse), "SCOORD");
      DSRImageReferenceValue image(s.imageClassUid.c_str(), s.imageUid.c_str(), OFFalse);
      if (s.frame > 0) image.getFrameList().addItem(s.frame);
      child(T::RT_selectedFrom, T::VT_Image, DSRCodedEntryValue()).setImageReference(image, OFFalse);
      tree.goUp();
    }
    if (s.num) tree.goUp();
  }
  DcmFileFormat out;
  check(doc.write(*out.getDataset()), "writing the data set");
  check(out.saveFile(path.c_str(), EXS_LittleEndianExplicit), "saving");
}

// ---- reading the CLI's answers ----

QJsonObject runJson(const std::vector<std::string>& args) {
  const ProcessResult r = runCli(args);
  EXPECT_TRUE(exitedInTime(r));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  const QJsonDocument d = QJsonDocument::fromJson(QByteArray::fromStdString(r.out));
  EXPECT_TRUE(d.isObject()) << r.out;
  return d.object();
}

// The refusal contract: exit 1, one `error:` line, nothing on stdout, no markups file.
std::string expectRefused(const std::vector<std::string>& args, const std::string& mrk) {
  std::vector<std::string> withMrk = args;
  withMrk.insert(withMrk.end(), {"--json", "--mrk", mrk});
  const ProcessResult r = runCli(withMrk);
  EXPECT_TRUE(exitedInTime(r));
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(mrk)) << mrk;
  return r.err;
}

Lps pointOf(const QJsonValue& v) {
  const QJsonArray a = v.toArray();
  EXPECT_EQ(a.size(), 3);
  return {a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble()};
}

::testing::AssertionResult near(const Lps& got, const Lps& want, double tol = kTolMm) {
  const double d = std::hypot(got[0] - want[0], got[1] - want[1], got[2] - want[2]);
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << got[0] << ", " << got[1] << ", " << got[2] << ") is " << d
                                       << " mm from (" << want[0] << ", " << want[1] << ", " << want[2] << ")";
}

void expectPoints(const QJsonObject& m, const std::vector<Lps>& want) {
  const QJsonArray pts = m.value("points_lps").toArray();
  ASSERT_EQ(pts.size(), int(want.size())) << m.value("label").toString().toStdString();
  for (int i = 0; i < pts.size(); ++i) EXPECT_TRUE(near(pointOf(pts.at(i)), want[size_t(i)])) << "point " << i;
}

double distance(const Lps& a, const Lps& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

std::array<float, 3> f3(const Lps& p) { return {float(p[0]), float(p[1]), float(p[2])}; }

const phantom::WrittenFile& fileOfSlice(const phantom::SeriesTruth& t, int k) {
  for (const auto& f : t.files) {
    if (f.sliceIndex == k) return f;
  }
  throw std::runtime_error("no file for slice " + std::to_string(k));
}

// ---- 2D SCOORD on referenced images (OHIF / Cornerstone) ----

TEST(SrReader, OhifRulerAngleAndArrowMapThroughTheObliqueImageGeometry) {
  const Series s = writeSeries("ohif-series");
  const phantom::SeriesTruth& t = s.truth;
  const double sx = t.grid.spacingMm.x, sy = t.grid.spacingMm.y;
  // The ruler: 12.25 columns and 4.25 rows apart on slice 2; its length in mm follows from
  // the pixel spacing alone (the image axes are orthonormal), whatever the orientation.
  const std::array<float, 2> r0{3.25f, 4.75f}, r1{15.5f, 9.0f};
  const double rulerMm = std::hypot((r1[0] - r0[0]) * sx, (r1[1] - r0[1]) * sy);
  // The angle on slice 4: vertex (10, 7), arms to (16, 7) (along the rows) and (10, 2)
  // (up the columns): 90 degrees in the patient, however anisotropic the pixels.
  const std::vector<std::array<float, 3>> angle{{16, 7, 0}, {10, 7, 0}, {10, 2, 0}};
  Shape ruler{"Length 1", kLengthNum, false, T::GT_Polyline, T::GT3_Polyline, {{r0[0], r0[1], 0}, {r1[0], r1[1], 0}},
              fileOfSlice(t, 2).sopInstanceUid, t.sopClassUid, 0, ""};
  ruler.num->value = rulerMm;
  Shape ang{"Angle 1", kAngleNum, false, T::GT_Polyline, T::GT3_Polyline, angle, fileOfSlice(t, 4).sopInstanceUid,
            t.sopClassUid, 0, ""};
  ang.num->value = 90;
  // The arrow's tip at (0, 0): the top-left corner of the image on slice 0.
  Shape arrow{"Arrow 1", std::nullopt, false, T::GT_Point, T::GT3_Point, {{0, 0, 0}}, fileOfSlice(t, 0).sopInstanceUid,
              t.sopClassUid, 1, ""};
  const std::string report = scratch("ohif") + "/ohif.dcm";
  writeReport(report, identityOf(s), {ruler, ang, arrow});

  const QJsonObject o = runJson({"sr", report, "--images", s.dir, "--json"});
  EXPECT_EQ(o.value("patient_id").toString(), "SR-READ-1");
  EXPECT_EQ(o.value("study_uid").toString().toStdString(), t.studyUid);
  EXPECT_EQ(o.value("series_uid").toString().toStdString(), t.seriesUid);
  EXPECT_EQ(o.value("frame_of_reference_uid").toString().toStdString(), t.frameOfReferenceUid);
  const QJsonArray ms = o.value("measurements").toArray();
  ASSERT_EQ(ms.size(), 3) << QJsonDocument(o).toJson().toStdString();

  const QJsonObject m0 = ms.at(0).toObject();
  EXPECT_EQ(m0.value("type").toString(), "ruler");
  EXPECT_EQ(m0.value("label").toString(), "Length 1");
  EXPECT_EQ(m0.value("unit").toString(), "mm");
  EXPECT_EQ(m0.value("value_source").toString(), "report");
  EXPECT_NEAR(m0.value("value").toDouble(), rulerMm, 1e-6);
  expectPoints(m0, {imagePointLps(t, 2, r0[0], r0[1]), imagePointLps(t, 2, r1[0], r1[1])});
  const QJsonArray rp = m0.value("points_lps").toArray();
  EXPECT_NEAR(distance(pointOf(rp.at(0)), pointOf(rp.at(1))), rulerMm, kTolMm);
  EXPECT_EQ(m0.value("image_sop_instance_uid").toString().toStdString(), fileOfSlice(t, 2).sopInstanceUid);

  const QJsonObject m1 = ms.at(1).toObject();
  EXPECT_EQ(m1.value("type").toString(), "angle");
  EXPECT_EQ(m1.value("unit").toString(), "deg");
  EXPECT_NEAR(m1.value("value").toDouble(), 90, 1e-9);
  std::vector<Lps> angleLps;
  for (const auto& p : angle) angleLps.push_back(imagePointLps(t, 4, p[0], p[1]));
  expectPoints(m1, angleLps);
  const QJsonArray ap = m1.value("points_lps").toArray();
  const Lps a = pointOf(ap.at(0)), b = pointOf(ap.at(1)), c = pointOf(ap.at(2));
  EXPECT_NEAR((a[0] - b[0]) * (c[0] - b[0]) + (a[1] - b[1]) * (c[1] - b[1]) + (a[2] - b[2]) * (c[2] - b[2]), 0, 1e-6);
  EXPECT_NEAR(distance(a, b), 6 * sx, kTolMm);  // six columns
  EXPECT_NEAR(distance(c, b), 5 * sy, kTolMm);  // five rows

  const QJsonObject m2 = ms.at(2).toObject();
  EXPECT_EQ(m2.value("type").toString(), "point");
  EXPECT_TRUE(m2.value("value").isNull());
  EXPECT_EQ(m2.value("value_source").toString(), "none");
  // The corner is half a pixel before the first pixel's centre along both image axes.
  const core::Vec3 corner = t.grid.indexToLps(-0.5, -0.5, 0);
  expectPoints(m2, {lps(corner)});
}

TEST(SrReader, BidirectionalGroupNamesEachAxis) {
  const Series s = writeSeries("bidi-series");
  const phantom::SeriesTruth& t = s.truth;
  const double sx = t.grid.spacingMm.x, sy = t.grid.spacingMm.y;
  const std::string image = fileOfSlice(t, 1).sopInstanceUid;
  // The long axis along the rows (columns 2..18), the short one along the columns (rows 3..11).
  Shape longAxis{"Bidi 1", Num{"103339001", "SCT", "Long Axis", 16 * sx, "mm"}, false, T::GT_Polyline, T::GT3_Polyline,
                 {{2, 7, 0}, {18, 7, 0}}, image, t.sopClassUid, 0, ""};
  Shape shortAxis{"Bidi 1", Num{"103340004", "SCT", "Short Axis", 8 * sy, "mm"}, false, T::GT_Polyline, T::GT3_Polyline,
                  {{10, 3, 0}, {10, 11, 0}}, image, t.sopClassUid, 0, "", true};
  const std::string report = scratch("bidi") + "/bidi.dcm";
  writeReport(report, identityOf(s), {longAxis, shortAxis});
  const QJsonArray ms = runJson({"sr", report, "--images", s.dir, "--json"}).value("measurements").toArray();
  ASSERT_EQ(ms.size(), 2);
  const QJsonObject l = ms.at(0).toObject(), sh = ms.at(1).toObject();
  EXPECT_EQ(l.value("label").toString(), "Bidi 1 (Long Axis)");
  EXPECT_EQ(sh.value("label").toString(), "Bidi 1 (Short Axis)");
  EXPECT_EQ(l.value("type").toString(), "ruler");
  EXPECT_EQ(sh.value("type").toString(), "ruler");
  expectPoints(l, {imagePointLps(t, 1, 2, 7), imagePointLps(t, 1, 18, 7)});
  expectPoints(sh, {imagePointLps(t, 1, 10, 3), imagePointLps(t, 1, 10, 11)});
  const QJsonArray lp = l.value("points_lps").toArray(), sp = sh.value("points_lps").toArray();
  EXPECT_NEAR(distance(pointOf(lp.at(0)), pointOf(lp.at(1))), 16 * sx, kTolMm);
  EXPECT_NEAR(distance(pointOf(sp.at(0)), pointOf(sp.at(1))), 8 * sy, kTolMm);
  EXPECT_NEAR(l.value("value").toDouble(), 16 * sx, 1e-6);
}

TEST(SrReader, PixelCentresLandOnTheWritersVoxelCentres) {
  const Series s = writeSeries("centre-series");
  const phantom::SeriesTruth& t = s.truth;
  std::vector<Shape> shapes;
  const std::vector<std::array<int, 3>> voxels{{0, 0, 0}, {19, 0, 1}, {0, 13, 3}, {19, 13, 4}, {7, 5, 2}};
  for (const auto& v : voxels) {
    shapes.push_back({"voxel", std::nullopt, false, T::GT_Point, T::GT3_Point, {{v[0] + 0.5f, v[1] + 0.5f, 0}},
                      fileOfSlice(t, v[2]).sopInstanceUid, t.sopClassUid, 0, ""});
  }
  const std::string report = scratch("centres") + "/centres.dcm";
  writeReport(report, identityOf(s), shapes);
  std::vector<std::string> files;
  for (const auto& f : t.files) files.push_back(f.path);
  const pacs::MeasurementReport r = pacs::readMeasurementReport(report, files);
  ASSERT_EQ(r.measurements.size(), voxels.size());
  for (size_t n = 0; n < voxels.size(); ++n) {
    const auto& v = voxels[n];
    ASSERT_EQ(r.measurements[n].pointsLps.size(), 1u);
    EXPECT_TRUE(near(r.measurements[n].pointsLps[0], lps(t.grid.indexToLps(v[0], v[1], v[2])))) << "voxel " << n;
  }
}

TEST(SrReader, EnhancedMultiFrameUsesTheReferencedFramesFunctionalGroups) {
  const Series s = writeSeries("enhanced-series", true);
  const phantom::SeriesTruth& t = s.truth;
  ASSERT_EQ(t.files.size(), 1u);
  ASSERT_EQ(t.frameSliceIndices.size(), 5u);
  const int frame = 4;  // 1-based, as Referenced Frame Number counts
  const int k = t.frameSliceIndices[size_t(frame - 1)];
  const std::array<float, 2> p0{2.5f, 11.25f}, p1{17.75f, 1.5f};
  Shape ruler{"Length 1", kLengthNum, false, T::GT_Polyline, T::GT3_Polyline, {{p0[0], p0[1], 0}, {p1[0], p1[1], 0}},
              t.files[0].sopInstanceUid, t.sopClassUid, frame, ""};
  ruler.num->value = std::hypot((p1[0] - p0[0]) * t.grid.spacingMm.x, (p1[1] - p0[1]) * t.grid.spacingMm.y);
  const std::string dir = scratch("enhanced");
  writeReport(dir + "/frame.dcm", identityOf(s), {ruler});
  const QJsonObject o = runJson({"sr", dir + "/frame.dcm", "--images", s.dir, "--json"});
  const QJsonArray ms = o.value("measurements").toArray();
  ASSERT_EQ(ms.size(), 1);
  expectPoints(ms.at(0).toObject(), {imagePointLps(t, k, p0[0], p0[1]), imagePointLps(t, k, p1[0], p1[1])});
  EXPECT_EQ(ms.at(0).toObject().value("image_frame").toInt(), frame);

  // Without a frame number, a point on a 5-frame image is nowhere in particular.
  ruler.frame = 0;
  writeReport(dir + "/no-frame.dcm", identityOf(s), {ruler});
  const std::string err = expectRefused({"sr", dir + "/no-frame.dcm", "--images", s.dir}, dir + "/out.mrk.json");
  EXPECT_NE(err.find("Referenced Frame Number"), std::string::npos) << err;
}

// ---- SCOORD3D from another viewer ----

TEST(SrReader, OtherViewersScoord3dRulerAngleAndPointWithMarkups) {
  const Series s = writeSeries("3d-series");
  const phantom::SeriesTruth& t = s.truth;
  const core::Vec3 u = core::column(t.grid.direction, 0), v = core::column(t.grid.direction, 1),
                   w = core::column(t.grid.direction, 2);
  const core::Vec3 start = t.grid.centreLps();
  // A ruler 23.5 mm long along the slice normal; an angle of 60 degrees at the vertex
  // between arms along u and along cos60 u + sin60 v; a point.
  const Lps a = lps(start), b = lps(start + 23.5 * core::normalized(w));
  const core::Vec3 vertex = start + core::Vec3{4, -3, 2};
  const Lps a0 = lps(vertex + 20.0 * u), a1 = lps(vertex), a2 = lps(vertex + 15.0 * (0.5 * u + (std::sqrt(3.0) / 2) * v));
  const Lps point = lps(start + core::Vec3{-1.5, 2.25, 0.75});
  Shape ruler{"ruler A", kLengthNum, true, T::GT_Polyline, T::GT3_Polyline, {f3(a), f3(b)}, "", "", 0, t.frameOfReferenceUid};
  ruler.num->value = 23.5;
  Shape angle{"angle A", kAngleNum, true, T::GT_Polyline, T::GT3_Polyline, {f3(a0), f3(a1), f3(a2)}, "", "", 0,
              t.frameOfReferenceUid};
  angle.num->value = 60;
  // No NUM: a ruler whose length the reader measures itself.
  Shape bare{"bare", std::nullopt, true, T::GT_Polyline, T::GT3_Polyline, {f3(a0), f3(a1)}, "", "", 0, t.frameOfReferenceUid};
  Shape pick{"spot", std::nullopt, true, T::GT_Point, T::GT3_Point, {f3(point)}, "", "", 0, t.frameOfReferenceUid};
  // The report sits inside the images folder, as a retrieved study's would.
  const std::string report = s.dir + "/report.dcm";
  writeReport(report, identityOf(s), {ruler, angle, bare, pick});
  const std::string mrk = scratch("3d") + "/out.mrk.json";

  const QJsonObject o = runJson({"sr", report, "--images", s.dir, "--json", "--mrk", mrk});
  const QJsonArray ms = o.value("measurements").toArray();
  ASSERT_EQ(ms.size(), 4);
  const QJsonObject m0 = ms.at(0).toObject(), m1 = ms.at(1).toObject(), m2 = ms.at(2).toObject(), m3 = ms.at(3).toObject();
  EXPECT_EQ(m0.value("type").toString(), "ruler");
  EXPECT_NEAR(m0.value("value").toDouble(), 23.5, 1e-9);
  expectPoints(m0, {a, b});
  EXPECT_EQ(m1.value("type").toString(), "angle");
  EXPECT_EQ(m1.value("unit").toString(), "deg");
  EXPECT_NEAR(m1.value("value").toDouble(), 60, 1e-9);
  expectPoints(m1, {a0, a1, a2});
  EXPECT_EQ(m2.value("type").toString(), "ruler");
  EXPECT_EQ(m2.value("value_source").toString(), "points");
  EXPECT_NEAR(m2.value("value").toDouble(), 20.0, kTolMm);
  EXPECT_EQ(m2.value("unit").toString(), "mm");
  EXPECT_EQ(m3.value("type").toString(), "point");
  EXPECT_EQ(m3.value("label").toString(), "spot");
  expectPoints(m3, {point});

  const markups::Document d = markups::readMarkupsFile(mrk);
  ASSERT_EQ(d.lines.size(), 2u);
  ASSERT_EQ(d.angles.size(), 1u);
  ASSERT_EQ(d.points.size(), 1u);
  EXPECT_EQ(d.lines[0].name, "ruler A");
  EXPECT_TRUE(near(lps(d.lines[0].pointsLps[0]), a));
  EXPECT_TRUE(near(lps(d.lines[0].pointsLps[1]), b));
  EXPECT_NEAR(d.lines[0].lengthMm(), 23.5, kTolMm);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(near(lps(d.angles[0].pointsLps[size_t(i)]), std::vector<Lps>{a0, a1, a2}[size_t(i)]));
  EXPECT_NEAR(d.angles[0].angleDeg(), 60, 1e-4);
  EXPECT_TRUE(near(lps(d.points[0].positionLps), point));
  EXPECT_EQ(d.points[0].label, "spot");
}

// ---- Sightline's own reports ----

TEST(SrReader, OwnReportRoundTripsExactly) {
  const Series s = writeSeries("own-series");
  const phantom::SeriesTruth& t = s.truth;
  // Values a float32 holds exactly, so what comes back is exactly what was written.
  pacs::SrContent c;
  c.picks.push_back({{-12.25, 30.5, 47.125}, "wysiwyp", "centre"});
  c.picks.push_back({{3.0, -8.75, 51.5}, "first-hit", "front"});
  c.rulers.push_back({{-10.5, 20.25, 44.0}, {-7.5, 24.25, 44.0}});  // 3-4-5: 5 mm
  const std::string report = scratch("own") + "/own.dcm";
  pacs::writeMeasurementReport(t.files[0].path, c, report);

  std::vector<std::string> files;
  for (const auto& f : t.files) files.push_back(f.path);
  const pacs::MeasurementReport r = pacs::readMeasurementReport(report, files);
  EXPECT_EQ(r.patientId, "SR-READ-1");
  EXPECT_EQ(r.studyUid, t.studyUid);
  EXPECT_EQ(r.series.frameOfReferenceUid, t.frameOfReferenceUid);
  ASSERT_EQ(r.measurements.size(), 3u);
  for (int n = 0; n < 2; ++n) {
    const pacs::SrMeasurement& m = r.measurements[size_t(n)];
    EXPECT_EQ(m.type, "point");
    EXPECT_EQ(m.label, "pick " + std::to_string(n + 1));
    ASSERT_EQ(m.pointsLps.size(), 1u);
    EXPECT_EQ(m.pointsLps[0], c.picks[size_t(n)].lps);
    EXPECT_FALSE(m.hasValue);
  }
  const pacs::SrMeasurement& ruler = r.measurements[2];
  EXPECT_EQ(ruler.type, "ruler");
  EXPECT_EQ(ruler.label, "ruler 1");
  ASSERT_EQ(ruler.pointsLps.size(), 2u);
  EXPECT_EQ(ruler.pointsLps[0], c.rulers[0].a);
  EXPECT_EQ(ruler.pointsLps[1], c.rulers[0].b);
  EXPECT_EQ(ruler.unit, "mm");
  EXPECT_FALSE(ruler.valueFromPoints);
  EXPECT_NEAR(ruler.value, 5.0, 1e-9);

  // The same through the CLI: one plain line per measurement.
  const ProcessResult p = runCli({"sr", report, "--images", s.dir});
  ASSERT_TRUE(exitedInTime(p));
  ASSERT_EQ(p.exitCode, 0) << p.err;
  EXPECT_EQ(std::count(p.out.begin(), p.out.end(), '\n'), 3) << p.out;
  EXPECT_NE(p.out.find("ruler 'ruler 1' 5.000 mm at (-10.500, 20.250, 44.000) (-7.500, 24.250, 44.000)"), std::string::npos)
      << p.out;
}

// ---- what is refused ----

class SrRefusal : public ::testing::Test {
 protected:
  void SetUp() override {
    series_ = writeSeries("refusal-series");
    dir_ = scratch("refusal");
    mrk_ = dir_ + "/never.mrk.json";
    const phantom::SeriesTruth& t = series_.truth;
    ruler2d_ = {"Length 1", kLengthNum, false, T::GT_Polyline, T::GT3_Polyline, {{1, 1, 0}, {5, 5, 0}},
                fileOfSlice(t, 1).sopInstanceUid, t.sopClassUid, 0, ""};
    point3d_ = {"spot", std::nullopt, true, T::GT_Point, T::GT3_Point, {{1, 2, 3}}, "", "", 0, t.frameOfReferenceUid};
  }
  std::string refused(const Identity& id, const std::vector<Shape>& shapes) {
    const std::string path = dir_ + "/report.dcm";
    fs::remove(path);
    writeReport(path, id, shapes);
    return expectRefused({"sr", path, "--images", series_.dir}, mrk_);
  }
  Series series_;
  std::string dir_, mrk_;
  Shape ruler2d_, point3d_;
};

TEST_F(SrRefusal, AnotherPatientNamesBothPatients) {
  Identity other = identityOf(series_);
  other.patientId = "SOMEONE-ELSE";
  const std::string err = refused(other, {ruler2d_});
  EXPECT_NE(err.find("SOMEONE-ELSE"), std::string::npos) << err;
  EXPECT_NE(err.find("SR-READ-1"), std::string::npos) << err;

  // The same ID under another name is refused too, naming both names.
  Identity renamed = identityOf(series_);
  renamed.patientName = "Other^Person";
  const std::string byName = refused(renamed, {point3d_});
  EXPECT_NE(byName.find("Other^Person"), std::string::npos) << byName;
  EXPECT_NE(byName.find("Reader^Sr"), std::string::npos) << byName;
}

TEST_F(SrRefusal, AnotherStudy) {
  Identity other = identityOf(series_);
  other.studyUid = "1.2.826.0.1.3680043.2.1125.99.1";
  const std::string err = refused(other, {point3d_});
  EXPECT_NE(err.find(other.studyUid), std::string::npos) << err;
  EXPECT_NE(err.find(series_.truth.studyUid), std::string::npos) << err;
}

TEST_F(SrRefusal, AnotherFrameOfReference) {
  Shape elsewhere = point3d_;
  elsewhere.frameOfReference = "1.2.826.0.1.3680043.2.1125.99.2";
  const std::string err = refused(identityOf(series_), {elsewhere});
  EXPECT_NE(err.find(elsewhere.frameOfReference), std::string::npos) << err;
  EXPECT_NE(err.find(series_.truth.frameOfReferenceUid), std::string::npos) << err;
}

TEST_F(SrRefusal, AnImageNotInTheSeries) {
  Shape stray = ruler2d_;
  stray.imageUid = "1.2.826.0.1.3680043.2.1125.99.3";
  const std::string err = refused(identityOf(series_), {stray});
  EXPECT_NE(err.find(stray.imageUid), std::string::npos) << err;
  // An image of another series of the same patient and study is not this series' either.
  const Series other = writeSeries("refusal-other-series", false, series_.truth.studyUid);
  ASSERT_EQ(other.truth.studyUid, series_.truth.studyUid);
  stray.imageUid = fileOfSlice(other.truth, 1).sopInstanceUid;
  const std::string err2 = refused(identityOf(series_), {stray});
  EXPECT_NE(err2.find(stray.imageUid), std::string::npos) << err2;
}

TEST_F(SrRefusal, NotAReportUnreadableOrNothingMeasurable) {
  const std::string image = series_.truth.files[0].path;
  const std::string notSr = expectRefused({"sr", image, "--images", series_.dir}, mrk_);
  EXPECT_NE(notSr.find("not a DICOM structured report"), std::string::npos) << notSr;
  const std::string missing = expectRefused({"sr", dir_ + "/absent.dcm", "--images", series_.dir}, mrk_);
  EXPECT_NE(missing.find("absent.dcm"), std::string::npos) << missing;
  std::ofstream(dir_ + "/garbage.dcm") << "not DICOM at all";
  expectRefused({"sr", dir_ + "/garbage.dcm", "--images", series_.dir}, mrk_);
  // A report with groups but no coordinates.
  const std::string empty = refused(identityOf(series_), {});
  EXPECT_NE(empty.find("no measurement with coordinates"), std::string::npos) << empty;
}

TEST_F(SrRefusal, StringsFromTheFileAreEscaped) {
  // A tracking identifier with an escape sequence, a quote and a backslash: plain output
  // shows the escape as text, JSON carries the string exactly.
  Shape hostile = point3d_;
  hostile.trackingId = "red\x1b[31m \"quoted\" back\\slash";
  const std::string report = dir_ + "/hostile.dcm";
  writeReport(report, identityOf(series_), {hostile});
  const ProcessResult plain = runCli({"sr", report, "--images", series_.dir});
  ASSERT_TRUE(exitedInTime(plain));
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_EQ(plain.out.find('\x1b'), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find("red\\x1b[31m"), std::string::npos) << plain.out;
  const QJsonObject o = runJson({"sr", report, "--images", series_.dir, "--json"});
  EXPECT_EQ(o.value("measurements").toArray().at(0).toObject().value("label").toString().toStdString(), hostile.trackingId);

  // And in an error: a patient ID with a control sequence.
  Identity id = identityOf(series_);
  id.patientId = "EVIL\x1b]0;title\x07";
  const std::string err = refused(id, {point3d_});
  EXPECT_EQ(err.find('\x1b'), std::string::npos) << err;
  EXPECT_EQ(err.find('\x07'), std::string::npos) << err;
  EXPECT_NE(err.find("EVIL\\x1b"), std::string::npos) << err;
}

// ---- several series in the folder ----

TEST(SrReader, SeveralSeriesTheReportsEvidenceOrSeriesChooses) {
  const Series s = writeSeries("several-a");
  // A second series of the same study beside the first.
  phantom::Voxels v;
  v.grid.dims = {8, 8, 3};
  v.int16Voxels.assign(size_t(v.grid.voxelCount()), 5);
  phantom::SeriesOptions o;
  o.patientId = "SR-READ-1";
  o.patientName = "Reader^Sr";
  o.studyUid = s.truth.studyUid;
  o.filePrefix = "OTHER";
  const phantom::SeriesTruth second = phantom::writeSeries(v, o, s.dir);
  Shape ruler{"Length 1", kLengthNum, false, T::GT_Polyline, T::GT3_Polyline, {{1, 1, 0}, {4, 5, 0}},
              fileOfSlice(s.truth, 3).sopInstanceUid, s.truth.sopClassUid, 0, ""};
  ruler.num->value = 1;
  const std::string dir = scratch("several");
  writeReport(dir + "/plain.dcm", identityOf(s), {ruler});
  const std::string err = expectRefused({"sr", dir + "/plain.dcm", "--images", s.dir}, dir + "/x.mrk.json");
  EXPECT_NE(err.find("--series"), std::string::npos) << err;
  const QJsonObject chosen = runJson({"sr", dir + "/plain.dcm", "--images", s.dir, "--series", s.truth.seriesUid, "--json"});
  EXPECT_EQ(chosen.value("series_uid").toString().toStdString(), s.truth.seriesUid);

  Identity withEvidence = identityOf(s);
  withEvidence.evidence.push_back({s.truth.seriesUid, fileOfSlice(s.truth, 3)});
  writeReport(dir + "/evidence.dcm", withEvidence, {ruler});
  const QJsonObject found = runJson({"sr", dir + "/evidence.dcm", "--images", s.dir, "--json"});
  ASSERT_EQ(found.value("measurements").toArray().size(), 1);
  expectPoints(found.value("measurements").toArray().at(0).toObject(),
               {imagePointLps(s.truth, 3, 1, 1), imagePointLps(s.truth, 3, 4, 5)});
  (void)second;
}

// ---- a peer tool reads the test's own report ----

TEST(SrReader, DsrdumpReadsTheOhifStyleReport) {
  if (::access(kDsrdump, X_OK) != 0) GTEST_SKIP() << kDsrdump << " is not installed (dcmtk)";
  const Series s = writeSeries("dump-series");
  Shape ruler{"Length 1", kLengthNum, false, T::GT_Polyline, T::GT3_Polyline, {{1, 1, 0}, {4, 5, 0}},
              fileOfSlice(s.truth, 3).sopInstanceUid, s.truth.sopClassUid, 0, ""};
  ruler.num->value = 1;
  const std::string report = scratch("dump") + "/ohif.dcm";
  writeReport(report, identityOf(s), {ruler});
  const ProcessResult r = testsupport::runProcess({kDsrdump, "+Pl", "+Pu", report});
  ASSERT_TRUE(exitedInTime(r));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("Imaging Measurement Report"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("POLYLINE"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(fileOfSlice(s.truth, 3).sopInstanceUid), std::string::npos) << r.out;
}

}  // namespace
