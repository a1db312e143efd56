// Curve markups (.mrk.json): what Slicer writes reads as the points it spells (LPS kept, RAS
// and um converted), written curves read back exactly, bad files are refused.
#include <QFile>
#include <QTemporaryDir>
#include <stdexcept>

#include <gtest/gtest.h>

#include "markups/curve_markup.h"

namespace {

class CurveMarkupTest : public ::testing::Test {
 protected:
  std::string write(const char* name, const QByteArray& text) const {
    const std::string p = (dir_.path() + "/" + name).toStdString();
    QFile f(QString::fromStdString(p));
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return p;
  }
  std::string path(const char* name) const { return (dir_.path() + "/" + name).toStdString(); }
  // The message of the error reading `text`, or "" when it reads.
  std::string refusal(const QByteArray& text) const {
    try {
      markups::readCurveMarkup(write("bad.mrk.json", text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  QTemporaryDir dir_;
};

QByteArray node(const QByteArray& system, const QByteArray& points, const QByteArray& extra = "") {
  return "{\"@schema\": \"https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/"
         "Resources/Schema/markups-schema-v1.0.3.json#\", \"markups\": [{\"type\": \"Curve\", " +
         extra + "\"coordinateSystem\": \"" + system + "\", \"controlPoints\": [" + points + "]}]}";
}

TEST_F(CurveMarkupTest, ReadsSlicersLpsAndRasCurves) {
  const QByteArray pts =
      "{\"id\": \"1\", \"label\": \"OC-1\", \"position\": [1.5, -2.0, 30.25], \"positionStatus\": \"defined\"},"
      "{\"id\": \"2\", \"label\": \"OC-2\", \"position\": [4, 5, 6], \"positionStatus\": \"missing\"},"
      "{\"id\": \"3\", \"label\": \"OC-3\", \"position\": [-7, 8, -9]}";
  const markups::CurveMarkup lps = markups::readCurveMarkup(write("lps.mrk.json", node("LPS", pts)));
  ASSERT_EQ(lps.pointsLps.size(), 2u);  // the missing point is skipped
  EXPECT_EQ(lps.pointsLps[0].x, 1.5);
  EXPECT_EQ(lps.pointsLps[0].y, -2.0);
  EXPECT_EQ(lps.pointsLps[0].z, 30.25);
  EXPECT_EQ(lps.pointsLps[1].z, -9);
  const markups::CurveMarkup ras = markups::readCurveMarkup(write("ras.mrk.json", node("RAS", pts)));
  EXPECT_EQ(ras.pointsLps[0].x, -1.5);
  EXPECT_EQ(ras.pointsLps[0].y, 2.0);
  EXPECT_EQ(ras.pointsLps[0].z, 30.25);
  const markups::CurveMarkup um =
      markups::readCurveMarkup(write("um.mrk.json", node("LPS", pts, "\"coordinateUnits\": \"um\", ")));
  EXPECT_DOUBLE_EQ(um.pointsLps[1].x, -0.007);
}

TEST_F(CurveMarkupTest, WrittenCurvesReadBackExactly) {
  markups::CurveMarkup c;
  c.name = "Aorta";
  c.pointsLps = {{0.1, 0.2, 0.3}, {1.0 / 3, -2.0 / 7, 1e-300}, {123456.789, -0.0, 5e20}};
  markups::writeCurveMarkup(path("c.mrk.json"), c);
  const markups::CurveMarkup back = markups::readCurveMarkup(path("c.mrk.json"));
  EXPECT_EQ(back.name, "Aorta");
  ASSERT_EQ(back.pointsLps.size(), 3u);
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 3; ++a) EXPECT_EQ(back.pointsLps[i][a], c.pointsLps[i][a]);
  const std::string json = markups::curveMarkupJson(c);
  EXPECT_NE(json.find("\"type\": \"Curve\""), std::string::npos);
  EXPECT_NE(json.find("\"coordinateSystem\": \"LPS\""), std::string::npos);
  EXPECT_NE(json.find("\"label\": \"Aorta-2\""), std::string::npos);
}

TEST_F(CurveMarkupTest, RefusesBadFilesNamingThem) {
  const QByteArray two = "{\"position\": [0, 0, 0]}, {\"position\": [0, 0, 1]}";
  EXPECT_NE(refusal("not json").find("invalid JSON"), std::string::npos);
  EXPECT_NE(refusal("{\"markups\": 3}").find("no \"markups\" array"), std::string::npos);
  EXPECT_NE(refusal("{\"markups\": [{\"type\": \"Fiducial\", \"controlPoints\": []}]}").find("no Curve"),
            std::string::npos);
  EXPECT_NE(refusal(node("IJK", two)).find("cannot be converted"), std::string::npos);
  EXPECT_NE(refusal(node("LPS", two, "\"coordinateUnits\": \"inch\", ")).find("unit"), std::string::npos);
  EXPECT_NE(refusal(node("LPS", "{\"position\": [0, 0, 0]}")).find("at least two points"), std::string::npos);
  EXPECT_NE(refusal(node("LPS", "{\"position\": [0, NaN, 0]}, {\"position\": [0, 0, 1]}")).find("invalid JSON"),
            std::string::npos);
  EXPECT_NE(refusal(node("LPS", "{\"position\": [0, 1e999, 0]}, {\"position\": [0, 0, 1]}")), "");
  EXPECT_NE(refusal(node("LPS", "{\"position\": [0, \"1\", 0]}, {\"position\": [0, 0, 1]}")).find("three numbers"),
            std::string::npos);
  EXPECT_NE(refusal(node("LPS", "{\"position\": [0, 0]}, {\"position\": [0, 0, 1]}")).find("control point 1"),
            std::string::npos);
  const std::string msg = refusal("[]");
  EXPECT_NE(msg.find("bad.mrk.json"), std::string::npos) << msg;
  EXPECT_THROW(markups::readCurveMarkup(path("absent.mrk.json")), std::runtime_error);
  EXPECT_THROW(markups::readCurveMarkup(dir_.path().toStdString()), std::runtime_error);
  // Writing refuses what reading would.
  EXPECT_THROW(markups::writeCurveMarkup(path("one.mrk.json"), {"T", {{0, 0, 0}}}), std::runtime_error);
  EXPECT_THROW(markups::writeCurveMarkup(path("nan.mrk.json"), {"T", {{0, 0, 0}, {0, NAN, 0}}}), std::runtime_error);
  EXPECT_FALSE(QFile::exists(QString::fromStdString(path("one.mrk.json"))));
  EXPECT_FALSE(QFile::exists(QString::fromStdString(path("nan.mrk.json"))));
  EXPECT_THROW(markups::writeCurveMarkup(path("missing/x.mrk.json"), {"T", {{0, 0, 0}, {1, 0, 0}}}), std::runtime_error);
}

}  // namespace
