// The Slicer markups file (ui/markups_file): points, rulers and angles written and read back
// equal; lengths and angles against hand-computed geometry; a Slicer-style RAS file
// converted to LPS; files that are not markups (or in a system that cannot be converted)
// refused with one message naming the file.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <filesystem>

#include "ui/markups_file.h"

namespace {

using core::Vec3;

QString scratch(const QString& name) {
  const auto dir = std::filesystem::path(SIGHTLINE_BINARY_DIR) / "markups-test-scratch";
  std::filesystem::create_directories(dir);
  return QString::fromStdString((dir / name.toStdString()).string());
}

QString writeText(const QString& name, const QByteArray& text) {
  const QString path = scratch(name);
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text);
  return path;
}

TEST(MarkupsFile, LengthsAndAnglesAreTheGeometrys) {
  EXPECT_DOUBLE_EQ(ui::lengthMm({"L", {Vec3{1, 2, 3}, Vec3{4, 6, 3}}}), 5.0);  // 3-4-5
  EXPECT_NEAR(ui::angleDeg({"A", {Vec3{10, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 7}}}), 90.0, 1e-12);
  EXPECT_NEAR(ui::angleDeg({"A", {Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{0.5, std::sqrt(3) / 2, 0}}}), 60.0, 1e-12);
  EXPECT_NEAR(ui::angleDeg({"A", {Vec3{1, 0, 0}, Vec3{0, 0, 0}, Vec3{-1, 1e-9, 0}}}), 180.0, 1e-6);
  EXPECT_EQ(ui::angleDeg({"A", {Vec3{1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}}), 0.0);  // an arm of no length
}

TEST(MarkupsFile, WrittenFilesReadBackEqual) {
  ui::Markups m;
  m.points = {{"P-1", {-12.5, 33.25, 101.125}, "wysiwyp centre"}, {"P-2", {0.1, -0.2, 1e-7}, ""}};
  m.lines = {{"L-1", {Vec3{1.0 / 3, 2, 3}, Vec3{-40, 5.5, 60}}}};
  m.angles = {{"A-1", {Vec3{10, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 10, 0}}}, {"A-2", {Vec3{1, 2, 3}, Vec3{4, 5, 6}, Vec3{7, 8, 10}}}};
  const QString path = scratch("roundtrip.mrk.json");
  QString error;
  ASSERT_TRUE(ui::writeMarkupsFile(path, m, &error)) << error.toStdString();
  const ui::Markups back = ui::readMarkupsFile(path);
  ASSERT_EQ(back.points.size(), 2u);
  ASSERT_EQ(back.lines.size(), 1u);
  ASSERT_EQ(back.angles.size(), 2u);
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

  // What Slicer reads: node types, LPS, and its measurement entries with the values.
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QJsonArray nodes = QJsonDocument::fromJson(f.readAll()).object()["markups"].toArray();
  ASSERT_EQ(nodes.size(), 4);
  EXPECT_EQ(nodes[0].toObject()["type"].toString(), "Fiducial");
  const QJsonObject line = nodes[1].toObject();
  EXPECT_EQ(line["type"].toString(), "Line");
  EXPECT_EQ(line["coordinateSystem"].toString(), "LPS");
  EXPECT_EQ(line["measurements"].toArray()[0].toObject()["name"].toString(), "length");
  EXPECT_DOUBLE_EQ(line["measurements"].toArray()[0].toObject()["value"].toDouble(), ui::lengthMm(m.lines[0]));
  const QJsonObject angle = nodes[2].toObject();
  EXPECT_EQ(angle["type"].toString(), "Angle");
  EXPECT_NEAR(angle["measurements"].toArray()[0].toObject()["value"].toDouble(), 90.0, 1e-12);
  EXPECT_EQ(angle["measurements"].toArray()[0].toObject()["units"].toString(), "deg");
}

TEST(MarkupsFile, ReadsSlicerRasFilesAsLps) {
  // As Slicer's documentation spells a markups file, in RAS.
  const QString path = writeText("ras.mrk.json", R"({"@schema": "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/markups-schema-v1.0.0.json#",
"markups": [{"type": "Line", "coordinateSystem": "RAS", "controlPoints": [
    { "label": "L-1", "position": [-53.5, -73.25, 4.0] },
    { "label": "L-2", "position": [49.75, 88.5, -2.0] }]},
  {"type": "Fiducial", "coordinateSystem": "RAS", "controlPoints": [{ "label": "F-1", "position": [1, 2, 3] }]}]})");
  const ui::Markups m = ui::readMarkupsFile(path);
  ASSERT_EQ(m.lines.size(), 1u);
  EXPECT_EQ(m.lines[0].pointsLps[0].x, 53.5);
  EXPECT_EQ(m.lines[0].pointsLps[0].y, 73.25);
  EXPECT_EQ(m.lines[0].pointsLps[0].z, 4.0);
  EXPECT_EQ(m.lines[0].name, "L-1");  // named by its order when the file has no name
  ASSERT_EQ(m.points.size(), 1u);
  EXPECT_EQ(m.points[0].positionLps.x, -1);
  EXPECT_EQ(m.points[0].positionLps.y, -2);
  EXPECT_EQ(m.points[0].label, "F-1");
}

TEST(MarkupsFile, RefusesWhatIsNotAMarkupsFile) {
  const QByteArray schema = R"("@schema": "https://example/markups-schema-v1.0.3.json#")";
  const std::vector<std::pair<const char*, QByteArray>> cases = {
      {"empty", ""},
      {"not-json", "this is not JSON"},
      {"tf", R"({"name": "ct-bone", "scalar_opacity": [[0, 0]]})"},
      {"no-list", "{" + schema + "}"},
      {"ijk", "{" + schema + R"(, "markups": [{"type": "Fiducial", "coordinateSystem": "IJK", "controlPoints": [{"position": [1, 2, 3]}]}]})"},
      {"curve", "{" + schema + R"(, "markups": [{"type": "Curve", "controlPoints": []}]})"},
      {"line-3", "{" + schema + R"(, "markups": [{"type": "Line", "controlPoints": [{"position": [1, 2, 3]}, {"position": [1, 2, 3]}, {"position": [1, 2, 3]}]}]})"},
      {"angle-2", "{" + schema + R"(, "markups": [{"type": "Angle", "controlPoints": [{"position": [1, 2, 3]}, {"position": [1, 2, 3]}]}]})"},
      {"two-coords", "{" + schema + R"(, "markups": [{"type": "Fiducial", "controlPoints": [{"position": [1, 2]}]}]})"},
      {"string-coord", "{" + schema + R"(, "markups": [{"type": "Fiducial", "controlPoints": [{"position": [1, "2", 3]}]}]})"},
  };
  for (const auto& [name, text] : cases) {
    const QString path = writeText(QString(name) + ".mrk.json", text);
    try {
      ui::readMarkupsFile(path);
      ADD_FAILURE() << name << " was read";
    } catch (const ui::MarkupsError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path.toStdString()), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  EXPECT_THROW(ui::readMarkupsFile(scratch("absent.mrk.json")), ui::MarkupsError);
  EXPECT_THROW(ui::readMarkupsFile(scratch("")), ui::MarkupsError);  // the folder
  QString error;
  EXPECT_FALSE(ui::writeMarkupsFile(scratch("no-such-folder/x.mrk.json"), {}, &error));
  EXPECT_TRUE(error.contains("no-such-folder"));
}

}  // namespace
