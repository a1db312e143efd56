// The transfer-function file (ui/rendering/tf_file): hand-written JSON reads as the values it spells,
// what the writer writes reads back identical, and every kind of bad file is refused with a
// message naming the file and the problem.
#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "picking/transfer_function.h"
#include "ui/rendering/tf_file.h"

namespace {

class TfFileTest : public ::testing::Test {
 protected:
  std::string path(const char* name) const { return (dir_.path() + "/" + name).toStdString(); }
  std::string write(const char* name, const QByteArray& text) const {
    QFile f(QString::fromStdString(path(name)));
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return path(name);
  }
  QByteArray contents(const std::string& p) const {
    QFile f(QString::fromStdString(p));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
  }
  // The message readTransferFunctionFile throws, "" when it does not throw.
  static std::string readError(const std::string& p) {
    try {
      ui::readTransferFunctionFile(p);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  QTemporaryDir dir_;
};

TEST_F(TfFileTest, HandWrittenJsonReadsAsTheValuesItSpells) {
  const std::string p = write("liver.json", R"({
    "name": "liver",
    "scalar_opacity": [[-1000, 0], [40, 0.125], [180.5, 0.75]],
    "color": [[-1000, 0, 0, 0], [180.5, 1, 0.5, 0.25]],
    "gradient_opacity": [[0, 0], [90, 1]],
    "opacity_unit_distance": 2.5,
    "sample_distance": 0.75,
    "shade": true})");
  const picking::TransferFunction tf = ui::readTransferFunctionFile(p);
  EXPECT_EQ(tf.name, "liver");
  using P2 = std::vector<std::array<double, 2>>;
  using P4 = std::vector<std::array<double, 4>>;
  EXPECT_EQ(tf.scalarOpacity.points, (P2{{-1000, 0}, {40, 0.125}, {180.5, 0.75}}));
  EXPECT_EQ(tf.color, (P4{{-1000, 0, 0, 0}, {180.5, 1, 0.5, 0.25}}));
  EXPECT_EQ(tf.gradientOpacity.points, (P2{{0, 0}, {90, 1}}));
  EXPECT_EQ(tf.opacityUnitDistanceMm, 2.5);
  EXPECT_EQ(tf.sampleDistanceMm, 0.75);
  EXPECT_TRUE(tf.shade);
}

TEST_F(TfFileTest, OptionalKeysTakeTheirDefaultsAndTheNameDefaultsToThePath) {
  const std::string p = write("minimal.json", R"({"scalar_opacity": [[0, 0], [100, 1]]})");
  const picking::TransferFunction tf = ui::readTransferFunctionFile(p);
  EXPECT_EQ(tf.name, p);
  EXPECT_TRUE(tf.color.empty());
  EXPECT_TRUE(tf.gradientOpacity.points.empty());
  EXPECT_EQ(tf.opacityUnitDistanceMm, 1.0);
  EXPECT_EQ(tf.sampleDistanceMm, 0.0);
  EXPECT_FALSE(tf.shade);
}

TEST_F(TfFileTest, WrittenFileReadsBackIdentical) {
  picking::TransferFunction tf;
  tf.name = "edited \"soft\" tissue \xc3\xa9";  // quotes and a non-ASCII letter
  // Numbers with no short decimal form: only a shortest-round-trip writer keeps them exact.
  tf.scalarOpacity.points = {{-1024.3, 0}, {0.1 + 0.2, 1.0 / 3}, {std::nextafter(400.0, 500.0), 0.7}, {1e6, 1}};
  tf.color = {{-1024.3, 0.1, 0.2, 0.3}, {1e6, 1.0 / 7, 2.0 / 3, 1}};
  tf.gradientOpacity.points = {{0, 0}, {1e-7, 0.5}, {123.456789012345, 1}};
  tf.opacityUnitDistanceMm = 0.7071067811865476;
  tf.sampleDistanceMm = 0.3333333333333333;
  tf.shade = true;
  const std::string p = path("round.json");
  ui::writeTransferFunctionFile(p, tf);
  const picking::TransferFunction back = ui::readTransferFunctionFile(p);
  EXPECT_EQ(back.name, tf.name);
  EXPECT_EQ(back.scalarOpacity.points, tf.scalarOpacity.points);
  EXPECT_EQ(back.color, tf.color);
  EXPECT_EQ(back.gradientOpacity.points, tf.gradientOpacity.points);
  EXPECT_EQ(back.opacityUnitDistanceMm, tf.opacityUnitDistanceMm);
  EXPECT_EQ(back.sampleDistanceMm, tf.sampleDistanceMm);
  EXPECT_EQ(back.shade, tf.shade);
  EXPECT_TRUE(ui::sameTransferFunction(back, tf));
}

TEST_F(TfFileTest, EveryPresetRoundTripsAndOmitsWhatItDoesNotHave) {
  for (const std::string& name : picking::presetNames()) {
    const picking::TransferFunction tf = picking::preset(name);
    const std::string p = path("preset.json");
    ui::writeTransferFunctionFile(p, tf);
    EXPECT_TRUE(ui::sameTransferFunction(ui::readTransferFunctionFile(p), tf)) << name;
    const QByteArray text = contents(p);
    EXPECT_FALSE(text.contains("gradient_opacity")) << name << ": a preset has no gradient opacity";
    EXPECT_FALSE(text.contains("sample_distance")) << name << ": a preset has no sample distance";
  }
}

TEST_F(TfFileTest, SameTransferFunctionSeesEveryField) {
  const picking::TransferFunction base = picking::preset("ct-bone");
  std::vector<picking::TransferFunction> changed(7, base);
  changed[0].name = "other";
  changed[1].scalarOpacity.points[1][1] = 0.01;
  changed[2].color[0][1] = 0.5;
  changed[3].gradientOpacity.points = {{0, 0}, {10, 1}};
  changed[4].opacityUnitDistanceMm = 2;
  changed[5].shade = !base.shade;
  changed[6].sampleDistanceMm = 0.5;
  EXPECT_TRUE(ui::sameTransferFunction(base, picking::preset("ct-bone")));
  for (size_t i = 0; i < changed.size(); ++i) EXPECT_FALSE(ui::sameTransferFunction(base, changed[i])) << i;
}

struct BadFile {
  const char* name;
  const char* json;  // nullptr: no file at all
  const char* problem;
};

TEST_F(TfFileTest, BadFilesAreRefusedNamingTheFileAndTheProblem) {
  const BadFile cases[] = {
      {"missing.json", nullptr, "does not exist"},
      {"empty.json", "", "invalid JSON"},
      {"not-json.json", "scalar_opacity: [[0, 0]]", "invalid JSON"},
      {"nan.json", R"({"scalar_opacity": [[0, NaN], [10, 1]]})", "invalid JSON"},
      {"array.json", "[[0, 0], [10, 1]]", "must hold a JSON object"},
      {"no-points.json", R"({"name": "x"})", "'scalar_opacity' must be an array of points"},
      {"empty-points.json", R"({"scalar_opacity": []})", "'scalar_opacity' is empty"},
      {"decreasing.json", R"({"scalar_opacity": [[0, 0], [100, 1], [50, 0.5]]})", "increasing values"},
      {"repeated.json", R"({"scalar_opacity": [[0, 0], [100, 1], [100, 0.5]]})", "increasing values"},
      {"opacity-2.json", R"({"scalar_opacity": [[0, 0], [10, 2]]})", "values must lie in [0, 1]"},
      {"short-point.json", R"({"scalar_opacity": [[0, 0], [10]]})", "needs 2 numbers"},
      {"string-number.json", R"({"scalar_opacity": [[0, 0], ["10", 1]]})", "non-number"},
      {"huge.json", R"({"scalar_opacity": [[0, 0], [1e999, 1]]})", "invalid JSON: illegal number"},
      {"colour-3.json", R"({"scalar_opacity": [[0, 0], [10, 1]], "color": [[0, 1, 1]]})", "needs 4 numbers"},
      {"bad-gradient.json", R"({"scalar_opacity": [[0, 0], [10, 1]], "gradient_opacity": 5})",
       "'gradient_opacity' must be an array"},
      {"sample-0.json", R"({"scalar_opacity": [[0, 0], [10, 1]], "sample_distance": 0})", "'sample_distance' must be a positive"},
      {"unit-neg.json", R"({"scalar_opacity": [[0, 0], [10, 1]], "opacity_unit_distance": -1})",
       "'opacity_unit_distance' must be a positive"},
      {"shade-yes.json", R"({"scalar_opacity": [[0, 0], [10, 1]], "shade": "yes"})", "'shade' must be true or false"},
      {"name-number.json", R"({"name": 7, "scalar_opacity": [[0, 0], [10, 1]]})", "'name' must be a string"},
      {"typo.json", R"({"scalar_opacity": [[0, 0], [10, 1]], "gradient_opacty": [[0, 0], [1, 1]]})",
       "unknown key 'gradient_opacty'"},
  };
  for (const BadFile& c : cases) {
    const std::string p = c.json ? write(c.name, c.json) : path(c.name);
    const std::string error = readError(p);
    EXPECT_EQ(error.rfind("transfer function " + p + ": ", 0), 0u) << c.name << ": " << error;
    EXPECT_NE(error.find(c.problem), std::string::npos) << c.name << ": " << error;
  }
}

TEST_F(TfFileTest, FoldersAndOversizedFilesAreNotRead) {
  QDir(dir_.path()).mkdir("folder.json");
  EXPECT_NE(readError(path("folder.json")).find("is not a regular file"), std::string::npos);
  const std::string big = write("big.json", QByteArray(2 << 20, ' '));
  EXPECT_NE(readError(big).find("too large"), std::string::npos) << readError(big);
}

TEST_F(TfFileTest, WriterRefusesWhatTheReaderWouldRefuseAndKeepsTheOldFile) {
  const std::string p = path("keep.json");
  ui::writeTransferFunctionFile(p, picking::preset("ct-bone"));
  const QByteArray before = contents(p);
  picking::TransferFunction repeated = picking::preset("ct-soft-tissue");
  repeated.scalarOpacity.points[2][0] = repeated.scalarOpacity.points[1][0];  // two points at one value
  picking::TransferFunction nan = picking::preset("ct-soft-tissue");
  nan.color[1][2] = std::numeric_limits<double>::quiet_NaN();
  picking::TransferFunction empty = picking::preset("ct-soft-tissue");
  empty.scalarOpacity.points.clear();
  for (const picking::TransferFunction& tf : {repeated, nan, empty}) {
    try {
      ui::writeTransferFunctionFile(p, tf);
      ADD_FAILURE() << "written although the reader would refuse it";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("transfer function " + p + ": not written: ", 0), 0u) << e.what();
    }
    EXPECT_EQ(contents(p), before) << "the existing file changed";
  }
}

TEST_F(TfFileTest, UnwritablePathIsReported) {
  const std::string p = path("no-such-folder/tf.json");
  try {
    ui::writeTransferFunctionFile(p, picking::preset("ct-bone"));
    ADD_FAILURE() << "no error for " << p;
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("transfer function " + p + ": cannot be written", 0), 0u) << e.what();
  }
}

}  // namespace
