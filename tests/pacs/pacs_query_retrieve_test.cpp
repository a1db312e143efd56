// sightline-cli pacs against a real Orthanc, over DICOMweb ("web") and DIMSE ("dimse"):
// query answers equal the uploaded files' UIDs and attributes (read back with DCMTK), a
// retrieved series loads voxel-identical to the folder it was uploaded from, a second get
// completes a partial folder, and refusals (password, AE titles, no server) are one
// error line and a non-zero exit.
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "tests/support/cli_run.h"

namespace fs = std::filesystem;
using pacstest::OrthancServer;
using testsupport::ProcessResult;

namespace {

struct Uploaded {
  std::unique_ptr<OrthancServer> server;
  std::vector<pacstest::WrittenSeries> series;  // [0], [1]: study A (CT); [2]: study B (MR)
  std::string serversFile;
};
Uploaded* uploaded = nullptr;

class PacsQueryRetrieve : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    if (!OrthancServer::missingReason().empty() || uploaded) return;
    pacstest::ensureQtApplication();
    uploaded = new Uploaded;
    phantom::SeriesOptions a;
    a.patientName = "Doe^Jane";
    a.patientId = "PAT-A";
    a.seriesDescription = "axial soft tissue";
    a.seriesNumber = 2;
    uploaded->series.push_back(pacstest::phantomSeries("query-a-1", {40, 36, 12}, a));
    a.studyUid = uploaded->series[0].studyUid;
    a.seriesDescription = "bone";
    a.seriesNumber = 3;
    a.transferSyntax = phantom::TransferSyntax::JpegLossless;
    uploaded->series.push_back(pacstest::phantomSeries("query-a-2", {24, 24, 6}, a));
    phantom::SeriesOptions b;
    b.modality = phantom::Modality::MR;
    b.patientName = "Roe^Richard";
    b.patientId = "PAT-B";
    b.seriesDescription = "t1";
    uploaded->series.push_back(pacstest::phantomSeries("query-b", {20, 20, 5}, b));
    uploaded->server = std::make_unique<OrthancServer>(pacstest::scratchFolder("orthanc-query"),
                                                       pacstest::seededStorage("query", uploaded->series));
    uploaded->serversFile = uploaded->server->writeServersFile(pacstest::scratchFolder("servers-query") + "/servers.json");
    ::setenv(OrthancServer::kPasswordEnv, OrthancServer::kPassword, 1);
  }
  static void TearDownTestSuite() {
    delete uploaded;
    uploaded = nullptr;
  }
  void SetUp() override {
    if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
  }

  // sightline-cli pacs SUBCOMMAND --servers FILE --server web|dimse ARGS...
  static ProcessResult pacs(const std::vector<std::string>& args, const std::string& serversFile = "") {
    std::vector<std::string> argv{"pacs", args.at(0), "--servers", serversFile.empty() ? uploaded->serversFile : serversFile,
                                  "--server", GetParam()};
    argv.insert(argv.end(), args.begin() + 1, args.end());
    return testsupport::runCli(argv);
  }
  // Checks, grouped below into few tests: ctest runs each test in a process of its own,
  // and each process starts (and stops) an Orthanc.
  void EchoAnswers();
  void StudiesEqualTheUploadedStudies();
  void StudyFiltersSelect();
  void SeriesEqualTheUploadedSeries();
  void RetrievedSeriesIsVoxelIdenticalAndAgainCompletesIt();
  void StudyRetrieveBringsEverySeries();
  void UnknownSeriesIsAnError();
  static QJsonObject json(const ProcessResult& r) { return QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object(); }
};

std::string first(const pacstest::WrittenSeries& s) { return s.files.at(0); }

void PacsQueryRetrieve::EchoAnswers() {
  const ProcessResult r = pacs({"echo"});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

void PacsQueryRetrieve::StudiesEqualTheUploadedStudies() {
  const ProcessResult r = pacs({"studies", "--json"});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::map<std::string, QJsonObject> byUid;
  for (const auto& v : json(r).value("studies").toArray()) byUid[v.toObject().value("uid").toString().toStdString()] = v.toObject();
  ASSERT_EQ(byUid.size(), 2u) << r.out;
  for (size_t n : {size_t(0), size_t(2)}) {
    const auto& s = uploaded->series[n];
    ASSERT_EQ(byUid.count(s.studyUid), 1u) << s.studyUid;
    const QJsonObject o = byUid[s.studyUid];
    const std::string file = first(s);
    EXPECT_EQ(o.value("patient_name").toString().toStdString(), pacstest::attribute(file, core::tag::PatientName));
    EXPECT_EQ(o.value("patient_id").toString().toStdString(), pacstest::attribute(file, core::tag::PatientID));
    EXPECT_EQ(o.value("date").toString().toStdString(), pacstest::attribute(file, core::tag::StudyDate));
    EXPECT_EQ(o.value("description").toString().toStdString(), pacstest::attribute(file, core::tag::StudyDescription));
    EXPECT_EQ(o.value("modalities").toArray(), QJsonArray{QString::fromStdString(pacstest::attribute(file, core::tag::Modality))});
    const int images = n == 0 ? int(uploaded->series[0].files.size() + uploaded->series[1].files.size())
                              : int(s.files.size());
    EXPECT_EQ(o.value("series").toInt(), n == 0 ? 2 : 1);
    EXPECT_EQ(o.value("images").toInt(), images);
  }
}

void PacsQueryRetrieve::StudyFiltersSelect() {
  auto uids = [&](std::vector<std::string> filter) {
    filter.insert(filter.begin(), "studies");
    filter.push_back("--json");
    const ProcessResult r = pacs(filter);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> out;
    for (const auto& v : json(r).value("studies").toArray()) out.push_back(v.toObject().value("uid").toString().toStdString());
    return out;
  };
  const std::vector<std::string> a{uploaded->series[0].studyUid}, b{uploaded->series[2].studyUid};
  EXPECT_EQ(uids({"--patient-id", "PAT-B"}), b);
  EXPECT_EQ(uids({"--patient-name", "Doe*"}), a);
  EXPECT_EQ(uids({"--modality", "MR"}), b);
  EXPECT_EQ(uids({"--date", "20200101-20201231"}), std::vector<std::string>{});
  EXPECT_EQ(uids({"--patient-id", "PAT-A", "--date", pacstest::attribute(first(uploaded->series[0]), core::tag::StudyDate)}), a);
}

void PacsQueryRetrieve::SeriesEqualTheUploadedSeries() {
  const ProcessResult r = pacs({"series", "--study", uploaded->series[0].studyUid, "--json"});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::map<std::string, QJsonObject> byUid;
  for (const auto& v : json(r).value("series").toArray()) byUid[v.toObject().value("uid").toString().toStdString()] = v.toObject();
  ASSERT_EQ(byUid.size(), 2u) << r.out;
  for (size_t n : {size_t(0), size_t(1)}) {
    const auto& s = uploaded->series[n];
    const QJsonObject o = byUid[s.seriesUid];
    EXPECT_EQ(o.value("number").toInt(), std::stoi(pacstest::attribute(first(s), core::tag::SeriesNumber)));
    EXPECT_EQ(o.value("modality").toString().toStdString(), pacstest::attribute(first(s), core::tag::Modality));
    EXPECT_EQ(o.value("description").toString().toStdString(), pacstest::attribute(first(s), core::tag::SeriesDescription));
    EXPECT_EQ(o.value("images").toInt(), int(s.files.size()));
  }
}

void PacsQueryRetrieve::RetrievedSeriesIsVoxelIdenticalAndAgainCompletesIt() {
  for (size_t n : {size_t(0), size_t(1)}) {  // uncompressed and JPEG lossless
    const auto& s = uploaded->series[n];
    const std::string out = pacstest::scratchFolder("get-" + GetParam() + std::to_string(n));
    ProcessResult r = pacs({"get", "--series", s.seriesUid, "--out", out});
    ASSERT_TRUE(testsupport::exitedInTime(r));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(pacstest::filesEndingWith(out, ".dcm"), int(s.files.size()));
    EXPECT_TRUE(pacstest::voxelIdentical(*pacstest::loadOnlySeries(out), *pacstest::loadOnlySeries(s.folder)));

    // A folder missing two images (and holding a stale temporary file) is completed.
    auto it = fs::directory_iterator(out);
    fs::remove(*it++);
    fs::remove(*it);
    std::ofstream(out + "/1.2.3.dcm.partial") << "half";
    r = pacs({"get", "--series", s.seriesUid, "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("(2 new)"), std::string::npos) << r.out;
    EXPECT_EQ(pacstest::filesEndingWith(out, ".partial"), 0);
    EXPECT_TRUE(pacstest::voxelIdentical(*pacstest::loadOnlySeries(out), *pacstest::loadOnlySeries(s.folder)));
  }
}

void PacsQueryRetrieve::StudyRetrieveBringsEverySeries() {
  const std::string out = pacstest::scratchFolder("get-study-" + GetParam());
  const ProcessResult r = pacs({"get", "--study", uploaded->series[0].studyUid, "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(io::scanFolder(out).size(), 2u);
}

void PacsQueryRetrieve::UnknownSeriesIsAnError() {
  const ProcessResult r = pacs({"get", "--series", "1.2.3.4.5.6.7", "--out", pacstest::scratchFolder("get-none")});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(testsupport::linesStartingWith(r.err, "error: ").size(), 1u) << r.err;
}

// One "error:" line, a non-zero exit, and the line says what happened.
void expectRefusal(const ProcessResult& r, const std::string& says) {
  ASSERT_TRUE(testsupport::exitedInTime(r));
  EXPECT_NE(r.exitCode, 0);
  const auto errors = testsupport::linesStartingWith(r.err, "error: ");
  ASSERT_EQ(errors.size(), 1u) << r.err;
  EXPECT_NE(errors[0].find(says), std::string::npos) << errors[0];
  EXPECT_EQ(r.err.find(OrthancServer::kPassword), std::string::npos) << "the password was printed";
}

TEST_P(PacsQueryRetrieve, RefusalsAreClearErrors) {
  const std::string dir = pacstest::scratchFolder("servers-broken-" + GetParam());
  OrthancServer::Entries e;
  if (GetParam() == "web") {
    ::setenv("SIGHTLINE_TEST_WRONG_PASSWORD", "not-the-password", 1);
    e.passwordEnv = "SIGHTLINE_TEST_WRONG_PASSWORD";
    expectRefusal(pacs({"studies"}, uploaded->server->writeServersFile(dir + "/wrong-password.json", e)),
                  "refused the credentials");
  } else {
    e.callingAet = "STRANGER";
    expectRefusal(pacs({"studies"}, uploaded->server->writeServersFile(dir + "/calling.json", e)), "STRANGER");
    e = {};
    e.calledAet = "NOTTHEPACS";
    expectRefusal(pacs({"echo"}, uploaded->server->writeServersFile(dir + "/called.json", e)), "rejected the association");
  }
  e = {};
  e.httpPort = e.dicomPort = pacstest::freePort();
  expectRefusal(pacs({"echo"}, uploaded->server->writeServersFile(dir + "/nobody.json", e)), "");
}

TEST_P(PacsQueryRetrieve, QueriesAnswerWhatWasUploaded) {
  EchoAnswers();
  StudiesEqualTheUploadedStudies();
  StudyFiltersSelect();
  SeriesEqualTheUploadedSeries();
}

TEST_P(PacsQueryRetrieve, RetrievesAreVoxelIdenticalAndComplete) {
  RetrievedSeriesIsVoxelIdenticalAndAgainCompletesIt();
  StudyRetrieveBringsEverySeries();
  UnknownSeriesIsAnError();
}

INSTANTIATE_TEST_SUITE_P(Protocols, PacsQueryRetrieve, ::testing::Values("web", "dimse"),
                         [](const auto& info) { return info.param; });

}  // namespace
