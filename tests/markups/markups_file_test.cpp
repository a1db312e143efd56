// The one markups library (markups/): points, rulers, angles and curves written and read back
// equal; lengths and angles against hand-computed geometry; Slicer-style RAS and um files
// converted to LPS mm; files that are not markups (or in a system that cannot be converted)
// refused with one message naming the file.
#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <filesystem>

#include "markups/markups_file.h"

namespace {

using core::Vec3;

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::path(SIGHTLINE_BINARY_DIR) / "markups-test-scratch";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string writeText(const std::string& name, const QByteArray& text) {
  const std::string path = scratch(name);
  QFile f(QString::fromStdString(path));
  EXPECT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text);
  return path;
}

TEST(MarkupsFile, LengthsAndAnglesAreTheGeometrys) {
  EXPECT_DOUBLE_EQ((markups::Line{"L", {Vec3{1, 2, 3}, Vec3{4, 6, 3}}}).lengthMm(), 5.0);  // 3-4-5
  EXPECT_NEAR((markups::Angle{"A", {Vec3{10, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 7}}}).angleDeg(), 90.0, 1e-12);
  EXPECT_NEAR((markups::Angle{"A", {Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{0.5, std::sqrt(3) / 2, 0}}}).angleDeg(), 60.0, 1e-12);
  EXPECT_NEAR((markups::Angle{"A", {Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{-1, 1e-9, 0}}}).angleDeg(), 180.0, 1e-6);
  EXPECT_EQ((markups::Angle{"A", {Vec3{1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}}).angleDeg(), 0.0);  // an arm of no length
  EXPECT_DOUBLE_EQ((markups::Curve{"C", {Vec3{0, 0, 0}, Vec3{3, 4, 0}, Vec3{3, 4, 12}}}).lengthMm(), 17.0);
}

TEST(MarkupsFile, WrittenFilesReadBackEqual) {
  markups::Document m;
  m.points = {{"P-1", {-12.5, 33.25, 101.125}, "wysiwyp centre"}, {"P-2", {0.1, -0.2, 1e-7}, ""}};
  m.lines = {{"L-1", {Vec3{1.0 / 3, 2, 3}, Vec3{-40, 5.5, 60}}}};
  m.angles = {{"A-1", {Vec3{10, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 10, 0}}}, {"A-2", {Vec3{1, 2, 3}, Vec3{4, 5, 6}, Vec3{7, 8, 10}}}};
  m.curves = {{"Aorta", {Vec3{0.1, 0.2, 0.3}, Vec3{1.0 / 3, -2.0 / 7, 1e-300}, Vec3{123456.789, -0.0, 5e20}}}};
  const std::string path = scratch("roundtrip.mrk.json");
  markups::writeMarkupsFile(path, m);
  const markups::Document back = markups::readMarkupsFile(path);
  ASSERT_EQ(back.points.size(), 2u);
  ASSERT_EQ(back.lines.size(), 1u);
  ASSERT_EQ(back.angles.size(), 2u);
  ASSERT_EQ(back.curves.size(), 1u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.points[i].label, m.points[i].label);
    EXPECT_EQ(back.points[i].description, m.points[i].description);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.points[i].positionLps[c], m.points[i].positionLps[c]);  // exact
  }
  EXPECT_EQ(back.lines[0].name, "L-1");
  for (int p = 0; p < 2; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.lines[0].pointsLps[size_t(p)][c], m.lines[0].pointsLps[size_t(p)][c]);
  EXPECT_EQ(back.angles[1].name, "A-2");
  for (int p = 0; p < 3; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.angles[1].pointsLps[size_t(p)][c], m.angles[1].pointsLps[size_t(p)][c]);
  EXPECT_EQ(back.curves[0].name, "Aorta");
  ASSERT_EQ(back.curves[0].pointsLps.size(), 3u);
  for (size_t p = 0; p < 3; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.curves[0].pointsLps[p][c], m.curves[0].pointsLps[p][c]);

  // What Slicer reads: node types, LPS, and its measurement entries with the values.
  QFile f(QString::fromStdString(path));
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
  EXPECT_TRUE(root["@schema"].toString().contains("markups-schema-v1.0.3"));
  const QJsonArray nodes = root["markups"].toArray();
  ASSERT_EQ(nodes.size(), 5);
  EXPECT_EQ(nodes[0].toObject()["type"].toString(), "Fiducial");
  const QJsonObject line = nodes[1].toObject();
  EXPECT_EQ(line["type"].toString(), "Line");
  EXPECT_EQ(line["coordinateSystem"].toString(), "LPS");
  EXPECT_EQ(line["coordinateUnits"].toString(), "mm");
  EXPECT_EQ(line["measurements"].toArray()[0].toObject()["name"].toString(), "length");
  EXPECT_DOUBLE_EQ(line["measurements"].toArray()[0].toObject()["value"].toDouble(), m.lines[0].lengthMm());
  const QJsonObject angle = nodes[2].toObject();
  EXPECT_EQ(angle["type"].toString(), "Angle");
  EXPECT_NEAR(angle["measurements"].toArray()[0].toObject()["value"].toDouble(), 90.0, 1e-12);
  EXPECT_EQ(angle["measurements"].toArray()[0].toObject()["units"].toString(), "deg");
  const QJsonObject curve = nodes[4].toObject();
  EXPECT_EQ(curve["type"].toString(), "Curve");
  EXPECT_EQ(curve["controlPoints"].toArray()[1].toObject()["label"].toString(), "Aorta-2");
}

TEST(MarkupsFile, ReadsSlicerRasAndMicrometreFilesAsLpsMm) {
  // As Slicer's documentation spells a markups file, in RAS.
  const std::string path = writeText("ras.mrk.json", R"({"@schema": "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.0.json#",
"markups": [{"type": "Line", "coordinateSystem": "RAS", "controlPoints": [
    { "label": "L-1", "position": [-53.5, -73.25, 4.0] },
    { "label": "L-2", "position": [49.75, 88.5, -2.0] }]},
  {"type": "Fiducial", "coordinateSystem": "RAS", "controlPoints": [{ "label": "F-1", "position": [1, 2, 3] }]},
  {"type": "Angle", "coordinateSystem": "LPS", "coordinateUnits": "um", "controlPoints": [
    { "position": [1000, 0, 0] }, { "position": [0, 0, 0], "positionStatus": "defined" },
    { "position": [9, 9, 9], "positionStatus": "missing" }, { "position": [0, 2500, 0] }]}]})");
  const markups::Document m = markups::readMarkupsFile(path);
  ASSERT_EQ(m.lines.size(), 1u);
  EXPECT_EQ(m.lines[0].pointsLps[0].x, 53.5);
  EXPECT_EQ(m.lines[0].pointsLps[0].y, 73.25);
  EXPECT_EQ(m.lines[0].pointsLps[0].z, 4.0);
  EXPECT_EQ(m.lines[0].name, "L-1");  // named by its order when the file has no name
  ASSERT_EQ(m.points.size(), 1u);
  EXPECT_EQ(m.points[0].positionLps.x, -1);
  EXPECT_EQ(m.points[0].positionLps.y, -2);
  EXPECT_EQ(m.points[0].label, "F-1");
  ASSERT_EQ(m.angles.size(), 1u);  // the missing point is skipped, um become mm
  EXPECT_DOUBLE_EQ(m.angles[0].pointsLps[0].x, 1.0);
  EXPECT_DOUBLE_EQ(m.angles[0].pointsLps[2].y, 2.5);
  EXPECT_NEAR(m.angles[0].angleDeg(), 90.0, 1e-12);
}

TEST(MarkupsFile, RefusesWhatIsNotAMarkupsFile) {
  const QByteArray schema = R"("@schema": "https://example/markups-schema-v1.0.3.json#")";
  const std::vector<std::pair<const char*, QByteArray>> cases = {
      {"empty", ""},
      {"not-json", "this is not JSON"},
      {"nan", "{" + schema + R"(, "markups": [{"type": "Fiducial", "controlPoints": [{"position": [1, NaN, 3]}]}]})"},
      {"tf", R"({"name": "ct-bone", "scalar_opacity": [[0, 0]]})"},
      {"other-schema", R"({"@schema": "https://example/tf-schema.json#", "markups": []})"},
      {"no-list", "{" + schema + "}"},
      {"ijk", "{" + schema + R"(, "markups": [{"type": "Fiducial", "coordinateSystem": "IJK", "controlPoints": [{"position": [1, 2, 3]}]}]})"},
      {"inch", "{" + schema + R"(, "markups": [{"type": "Fiducial", "coordinateUnits": "inch", "controlPoints": [{"position": [1, 2, 3]}]}]})"},
      {"plane", "{" + schema + R"(, "markups": [{"type": "Plane", "controlPoints": [{"position": [1, 2, 3]}]}]})"},
      {"curve-1", "{" + schema + R"(, "markups": [{"type": "Curve", "controlPoints": [{"position": [1, 2, 3]}]}]})"},
      {"line-3", "{" + schema + R"(, "markups": [{"type": "Line", "controlPoints": [{"position": [1, 2, 3]}, {"position": [1, 2, 3]}, {"position": [1, 2, 3]}]}]})"},
      {"angle-2", "{" + schema + R"(, "markups": [{"type": "Angle", "controlPoints": [{"position": [1, 2, 3]}, {"position": [1, 2, 3]}]}]})"},
      {"two-coords", "{" + schema + R"(, "markups": [{"type": "Fiducial", "controlPoints": [{"position": [1, 2]}]}]})"},
      {"string-coord", "{" + schema + R"(, "markups": [{"type": "Fiducial", "controlPoints": [{"position": [1, "2", 3]}]}]})"},
      {"huge-coord", "{" + schema + R"(, "markups": [{"type": "Fiducial", "controlPoints": [{"position": [1, 1e999, 3]}]}]})"},
  };
  for (const auto& [name, text] : cases) {
    const std::string path = writeText(std::string(name) + ".mrk.json", text);
    try {
      markups::readMarkupsFile(path);
      ADD_FAILURE() << name << " was read";
    } catch (const markups::MarkupsError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  EXPECT_THROW(markups::readMarkupsFile(scratch("absent.mrk.json")), markups::MarkupsError);
  EXPECT_THROW(markups::readMarkupsFile(scratch("")), markups::MarkupsError);  // the folder
  // Other node types are skipped on request (the curve reader does so).
  const markups::Document skipped = markups::readMarkupsFile(scratch("plane.mrk.json"), markups::OtherNodes::Skip);
  EXPECT_TRUE(skipped.empty());
}

TEST(MarkupsFile, WritingRefusesWhatReadingWould) {
  try {
    markups::writeMarkupsFile(scratch("no-such-folder/x.mrk.json"), {});
    ADD_FAILURE() << "written into a folder that does not exist";
  } catch (const markups::MarkupsError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos);
  }
  const std::string path = scratch("refused.mrk.json");
  std::filesystem::remove(path);
  markups::Document nan;
  nan.lines = {{"L-1", {Vec3{0, 0, 0}, Vec3{NAN, 0, 0}}}};
  EXPECT_THROW(markups::writeMarkupsFile(path, nan), markups::MarkupsError);
  markups::Document shortCurve;
  shortCurve.curves = {{"C", {Vec3{0, 0, 0}}}};
  EXPECT_THROW(markups::writeMarkupsFile(path, shortCurve), markups::MarkupsError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
