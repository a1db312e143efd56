// Nothing raw reaches the terminal (issue 25): series whose headers carry control characters
// and invalid UTF-8 (ESC sequences, CR, BEL, a lone 0x9b (CSI in Latin-1), 0xff, a cut 0xce,
// DEL, U+009B as valid UTF-8) in the series description, study description, patient name
// and the Series Instance UID, run through every sightline-cli command that reads a series
// (info in text, JSON and --stats, pick in text, JSON and with a wrong --series, bench-pick,
// trace in text and JSON, cpr, reslice, segment in text and JSON, sr on a report made from
// those headers) as child processes. Their stdout and stderr must hold
// no control byte but \n and \t, no C1 control, and only valid UTF-8; the UIDs, not being
// valid UIDs, are marked so in the messages that show them. (PACS answers: pacs_malformed.)
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/dicom_tags.h"
#include "pacs/sr_writer.h"
#include "tests/reliability/broken_corpus.h"
#include "tests/reliability/dicom_edit.h"
#include "tests/support/cli_run.h"
#include "tests/support/terminal_check.h"

namespace fs = std::filesystem;
using testsupport::ProcessResult;

namespace {

// What a hostile header holds: an OSC retitle, a colour and a screen clear, CR, BEL, DEL,
// a lone 0x9b, 0xff, a cut two-byte sequence (0xce) and U+009B written as valid UTF-8.
const std::string kHostile = "x\x1b]0;owned\x07 \x1b[31mred\x1b[2J\r over \x7f \x9b 1\xff \xce \xc2\x9b" "end";

class HostileHeaderText : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (fs::temp_directory_path() / ("sightline-hostile-text-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/in");
    // Two series, so pick warns which one it uses; both UIDs are invalid on purpose.
    phantom::SeriesOptions a, b;
    a.fileNaming = b.fileNaming = phantom::FileNaming::ByUid;
    b.seriesNumber = 2;
    const auto first = reliability::writeSmallSeries(dir_ + "/in/a", a);
    b.studyUid = first.studyUid;
    reliability::writeSmallSeries(dir_ + "/in/b", b);
    int k = 0;
    for (const char* sub : {"a", "b"}) {
      ++k;
      for (const auto& e : fs::directory_iterator(dir_ + "/in/" + sub)) {
        const std::string f = e.path().string();
        reliability::setElement(f, core::tag::SeriesDescription, "LO", kHostile);
        reliability::setElement(f, core::tag::StudyDescription, "LO", kHostile);
        reliability::setElement(f, core::tag::PatientName, "PN", kHostile);
        reliability::setElement(f, core::tag::SeriesInstanceUID, "UI",
                                k == 1 ? "1.2.\xff\xce.\x1b[2J" : "1.2.\x9b\r\x1b]0;uid\x07.2");
      }
    }
    std::ofstream(dir_ + "/rays.json") << R"({"rays": [{"origin": [-3, 0, -100], "direction": [0, 0, 1]},
      {"origin": [0, 0, -100], "direction": [0, 0, 1]}, {"origin": [3, 0, -100], "direction": [0, 0, 1]}]})";
    std::ofstream(dir_ + "/curve.mrk.json") << R"({"markups": [{"type": "Curve", "coordinateSystem": "LPS",
      "controlPoints": [{"position": [0, 0, -5]}, {"position": [0, 0, 0]}, {"position": [0, 0, 5]}]}]})";
  }
  static void TearDownTestSuite() {
    if (!std::getenv("KEEP")) fs::remove_all(dir_);
  }

  static std::string in() { return dir_ + "/in"; }
  static std::string at(const std::string& name) { return dir_ + "/" + name; }

  // Runs the command; both streams must be safe. Returns the result for further checks.
  static ProcessResult safeRun(const std::vector<std::string>& args) {
    const ProcessResult r = testsupport::runCli(args);
    EXPECT_TRUE(testsupport::exitedInTime(r)) << args[0];
    EXPECT_EQ(testsupport::firstUnsafe(r.out), "") << args[0] << " stdout";
    EXPECT_EQ(testsupport::firstUnsafe(r.err), "") << args[0] << " stderr";
    return r;
  }

  static std::string dir_;
};
std::string HostileHeaderText::dir_;

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

TEST_F(HostileHeaderText, InfoEscapesEveryHeaderString) {
  const ProcessResult text = safeRun({"info", in()});
  EXPECT_EQ(text.exitCode, 0) << text.summary();
  EXPECT_NE(text.out.find("(not a valid UID)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\\x1b]0;owned"), std::string::npos) << text.out;  // shown, escaped
  const ProcessResult json = safeRun({"info", in(), "--json"});
  EXPECT_EQ(json.exitCode, 0) << json.summary();
  EXPECT_NE(json.out.find("\\u001b"), std::string::npos) << json.out;
  EXPECT_NE(json.out.find("\\u009b"), std::string::npos) << json.out;
  const ProcessResult stats = safeRun({"info", in(), "--stats"});
  EXPECT_EQ(stats.exitCode, 0) << stats.summary();
}

TEST_F(HostileHeaderText, PickMarksTheInvalidUidItChose) {
  const ProcessResult r = safeRun(with({"pick", in()}, reliability::rayThroughSmallSeries()));
  EXPECT_EQ(r.exitCode, 0) << r.summary();
  const auto warnings = testsupport::linesStartingWith(r.err, "warning: 2 series");
  ASSERT_EQ(warnings.size(), 1u) << r.err;
  EXPECT_NE(warnings[0].find("(not a valid UID)"), std::string::npos) << warnings[0];
  const ProcessResult json = safeRun(with({"pick", in(), "--json"}, reliability::rayThroughSmallSeries()));
  EXPECT_EQ(json.exitCode, 0) << json.summary();
  const ProcessResult wrong = safeRun(with({"pick", in(), "--series", "9.9.\x1b[2J\xff"}, reliability::rayThroughSmallSeries()));
  EXPECT_NE(wrong.exitCode, 0);
  EXPECT_NE(wrong.err.find("(not a valid UID)"), std::string::npos) << wrong.err;
}

TEST_F(HostileHeaderText, BenchTraceCprAndResliceShowNothingRaw) {
  EXPECT_EQ(safeRun({"bench-pick", in(), "--rays", "20"}).exitCode, 0);
  EXPECT_EQ(safeRun({"trace", in(), "--rays", at("rays.json")}).exitCode, 0);
  EXPECT_EQ(safeRun({"trace", in(), "--rays", at("rays.json"), "--json"}).exitCode, 0);
  const ProcessResult cpr = safeRun({"cpr", in(), "--curve", at("curve.mrk.json"), "--out", at("cpr.nrrd")});
  EXPECT_EQ(cpr.exitCode, 0) << cpr.summary();
#if SIGHTLINE_RENDER
  const ProcessResult reslice = safeRun({"reslice", in(), "--point", "0", "0", "0", "--normal", "0", "0", "1", "--size", "16",
                                         "16", "--out", at("plane.nrrd")});
  EXPECT_EQ(reslice.exitCode, 0) << reslice.summary();
  // The NRRD header names the series: escaped there too, so a CR or LF cannot add a field.
  std::ifstream nrrd(at("plane.nrrd"), std::ios::binary);
  std::string head, line;
  while (std::getline(nrrd, line) && !line.empty()) head += line + "\n";
  EXPECT_EQ(testsupport::firstUnsafe(head), "");
#endif
}

TEST_F(HostileHeaderText, SegmentAndMeasurementReportsShowNothingRaw) {
  // segment: which series it grew in, and the values; an ambiguous folder's error names the UIDs.
  EXPECT_EQ(safeRun({"segment", in(), "--seed", "0", "0", "0"}).exitCode, 0);
  EXPECT_EQ(safeRun({"segment", in(), "--seed", "0", "0", "0", "--json"}).exitCode, 0);
  safeRun({"segment", in(), "--seed", "0", "0", "0", "--series", "1.2.\x1b[2J"});
  // sr: a report made from the hostile headers (its patient name is theirs), read back in
  // text and JSON, and against the other series (refused, naming both values).
  std::string image;
  for (const auto& e : fs::directory_iterator(in() + "/a")) image = e.path().string();
  ASSERT_FALSE(image.empty());
  pacs::writeMeasurementReport(image, {{{{0, 0, 0}, "wysiwyp", "centre"}}, {{{-2, 0, 0}, {2, 0, 0}}}}, at("report.dcm"));
  const ProcessResult sr = safeRun({"sr", at("report.dcm"), "--images", in() + "/a"});
  EXPECT_EQ(sr.exitCode, 0) << sr.summary();
  EXPECT_EQ(safeRun({"sr", at("report.dcm"), "--images", in() + "/a", "--json"}).exitCode, 0);
  safeRun({"sr", at("report.dcm"), "--images", in() + "/b"});
}

}  // namespace
