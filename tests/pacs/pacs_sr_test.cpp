// The DICOM SR Measurement Report: `sightline-cli pick ... --sr FILE` on a phantom series,
// checked by peer tools (dicom3tools' dciodvfy: no errors; DCMTK's dsrdump: the point
// equals the pick within 0.01 mm), patient and study from the source, new UIDs, then
// stored on a real Orthanc over DICOMweb (STOW-RS) and DIMSE (C-STORE) and found again by
// a query. A ruler written through pacs::writeMeasurementReport: its polyline ends and its
// length in mm as dsrdump shows them.
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdlib>
#include <regex>

#include "pacs/sr_writer.h"
#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "tests/support/cli_run.h"

using pacstest::OrthancServer;
using testsupport::ProcessResult;

namespace {

const char kDciodvfy[] = "/usr/bin/dciodvfy";
const char kDsrdump[] = "/usr/bin/dsrdump";

// The SCOORD3D items of `graphicType` in `dsrdump +Pl +Pu` output, which prints them as
// (POINT,"frame of reference UID",x/y/z) or (POLYLINE,"UID",x/y/z,x/y/z).
struct Coordinates {
  std::string frameOfReference;
  std::vector<std::array<double, 3>> points;
};
std::vector<Coordinates> coordinatesIn(const std::string& dump, const std::string& graphicType) {
  std::vector<Coordinates> out;
  const std::regex item("SCOORD3D:[^=]*=\\(" + graphicType + R"re(,"([0-9.]*)",([^)]*)\))re");
  const std::regex point(R"re(([-0-9.e+]+)/([-0-9.e+]+)/([-0-9.e+]+))re");
  for (std::sregex_iterator it(dump.begin(), dump.end(), item), end; it != end; ++it) {
    Coordinates c;
    c.frameOfReference = (*it)[1];
    const std::string list = (*it)[2];
    for (std::sregex_iterator p(list.begin(), list.end(), point); p != end; ++p) {
      c.points.push_back({std::stod((*p)[1]), std::stod((*p)[2]), std::stod((*p)[3])});
    }
    out.push_back(c);
  }
  return out;
}

class PacsSr : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* tool : {kDciodvfy, kDsrdump}) {
      if (::access(tool, X_OK) != 0) GTEST_SKIP() << tool << " is not installed (scripts/setup installs dicom3tools and dcmtk)";
    }
    phantom::SeriesOptions o;
    o.patientName = "Sr^Patient";
    o.patientId = "PAT-SR";
    series_ = pacstest::phantomSeries("sr-source", {48, 48, 16}, o);
  }
  pacstest::WrittenSeries series_;
};

TEST_F(PacsSr, PickReportIsValidAndHoldsThePick) {
  const std::string out = pacstest::scratchFolder("sr-pick") + "/pick.dcm";
  // Down the y axis through the middle of the disc the phantom holds in every slice.
  const ProcessResult r = testsupport::runCli({"pick", series_.folder, "--ray", "-1.2", "-200", "118.75", "0", "1", "0",
                                               "--position", "front", "--json", "--sr", out});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonObject pick = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object();
  ASSERT_TRUE(pick.value("hit").toBool()) << r.out;
  const QJsonArray p = pick.value("position").toArray();

  const ProcessResult v = testsupport::runProcess({kDciodvfy, out});
  ASSERT_TRUE(testsupport::exitedInTime(v));
  EXPECT_TRUE(testsupport::linesStartingWith(v.err + v.out, "Error").empty()) << v.err << v.out;

  const ProcessResult d = testsupport::runProcess({kDsrdump, "+Pl", "+Pu", out});
  ASSERT_EQ(d.exitCode, 0) << d.err;
  const auto items = coordinatesIn(d.out, "POINT");
  ASSERT_EQ(items.size(), 1u) << d.out;
  ASSERT_EQ(items[0].points.size(), 1u) << d.out;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(items[0].points[0][size_t(c)], p.at(c).toDouble(), 0.01) << d.out;
  EXPECT_NE(d.out.find("Imaging Measurement Report"), std::string::npos);
  EXPECT_NE(d.out.find("wysiwyp-front"), std::string::npos) << "the picking method and position";

  const std::string source = series_.files.at(0);
  for (const core::DicomTag& tag : {core::tag::PatientName, core::tag::PatientID, core::tag::StudyInstanceUID}) {
    EXPECT_EQ(pacstest::attribute(out, tag), pacstest::attribute(source, tag)) << tag.keyword;
  }
  EXPECT_NE(pacstest::attribute(out, core::tag::SeriesInstanceUID), series_.seriesUid);
  EXPECT_NE(pacstest::attribute(out, core::tag::SOPInstanceUID), pacstest::attribute(source, core::tag::SOPInstanceUID));
  EXPECT_EQ(items[0].frameOfReference, pacstest::attribute(source, core::tag::FrameOfReferenceUID)) << "the series' frame of reference";

  // A second write to the same file is refused, never overwritten.
  const ProcessResult again = testsupport::runCli({"pick", series_.folder, "--ray", "-1.2", "-200", "118.75", "0", "1", "0", "--sr", out});
  EXPECT_NE(again.exitCode, 0);
  EXPECT_EQ(testsupport::linesStartingWith(again.err, "error: ").size(), 1u) << again.err;
}

TEST_F(PacsSr, RulerReportHoldsItsEndsAndLength) {
  const std::string out = pacstest::scratchFolder("sr-ruler") + "/ruler.dcm";
  pacs::SrRuler ruler{{-10.5, 3.25, 101}, {20, -7.75, 131.5}};
  pacs::writeMeasurementReport(series_.files.at(0), {{}, {ruler}}, out);
  const ProcessResult v = testsupport::runProcess({kDciodvfy, out});
  EXPECT_TRUE(testsupport::linesStartingWith(v.err + v.out, "Error").empty()) << v.err << v.out;
  const ProcessResult d = testsupport::runProcess({kDsrdump, "+Pl", "+Pu", out});
  const auto items = coordinatesIn(d.out, "POLYLINE");
  ASSERT_EQ(items.size(), 1u) << d.out;
  const auto& ends = items[0].points;
  ASSERT_EQ(ends.size(), 2u) << d.out;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(ends[0][size_t(c)], ruler.a[size_t(c)], 0.01);
    EXPECT_NEAR(ends[1][size_t(c)], ruler.b[size_t(c)], 0.01);
  }
  const double length = std::hypot(30.5, 11.0, 30.5);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(d.out, m, std::regex(R"re(Length"\)="([0-9.]+)" \(mm,UCUM)re"))) << d.out;
  EXPECT_NEAR(std::stod(m[1]), length, 0.001);
}

TEST_F(PacsSr, StoredReportsAreFoundByAQuery) {
  if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
  pacstest::ensureQtApplication();
  OrthancServer server(pacstest::scratchFolder("orthanc-sr"), pacstest::seededStorage("sr", {series_}));
  const std::string servers = server.writeServersFile(pacstest::scratchFolder("servers-sr") + "/servers.json");
  ::setenv(OrthancServer::kPasswordEnv, OrthancServer::kPassword, 1);
  const std::string dir = pacstest::scratchFolder("sr-store");
  std::vector<std::string> srSeries;
  for (const std::string protocol : {"web", "dimse"}) {
    const std::string file = dir + "/" + protocol + ".dcm";
    pacs::SrPick pick{{1, 2, 3}, "wysiwyp", "centre"};
    pacs::writeMeasurementReport(series_.files.at(0), {{pick}, {}}, file);
    srSeries.push_back(pacstest::attribute(file, core::tag::SeriesInstanceUID));
    const ProcessResult r = testsupport::runCli({"pacs", "store", "--servers", servers, "--server", protocol, file});
    ASSERT_TRUE(testsupport::exitedInTime(r));
    EXPECT_EQ(r.exitCode, 0) << r.err;
  }
  const ProcessResult q = testsupport::runCli({"pacs", "series", "--servers", servers, "--server", "web", "--study",
                                               series_.studyUid, "--json"});
  ASSERT_EQ(q.exitCode, 0) << q.err;
  std::vector<std::string> found;
  for (const auto& s : QJsonDocument::fromJson(QByteArray::fromStdString(q.out)).object().value("series").toArray()) {
    if (s.toObject().value("modality").toString() == "SR") found.push_back(s.toObject().value("uid").toString().toStdString());
  }
  std::sort(found.begin(), found.end());
  std::sort(srSeries.begin(), srSeries.end());
  EXPECT_EQ(found, srSeries) << q.out;
}

}  // namespace
