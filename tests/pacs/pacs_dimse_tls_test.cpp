// DIMSE over DICOM TLS, directly against Orthanc with DicomTlsEnabled (its DICOM port then
// speaks TLS only) and client certificates required. The certificates are made here with
// the openssl CLI: a CA that signs the server's and the client's, and a second CA that
// signs nothing of the server's. Checks: echo, a query, a store and a C-GET over TLS (the
// retrieved series loads voxel-identical to the folder it was uploaded from); a servers
// file trusting the wrong CA, a client certificate the server does not trust, plain DIMSE
// to the TLS port and an unreadable certificate file each end in one error line and a
// non-zero exit within the timeout; with "verify": false the wrong CA connects.
#include <gtest/gtest.h>

#include <unistd.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <fstream>
#include <memory>

#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "tests/support/cli_run.h"

using pacstest::OrthancServer;
using testsupport::ProcessResult;

namespace {

const char kOpenssl[] = "/usr/bin/openssl";

void openssl(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kOpenssl};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcessResult r = testsupport::runProcess(argv);
  if (r.exitCode != 0) throw std::runtime_error("openssl " + args[0] + ": " + r.err);
}

// dir/NAME.pem and dir/NAME.key: a self-signed CA, or a certificate signed by `ca`.
void makeCa(const std::string& dir, const std::string& name) {
  openssl({"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", dir + "/" + name + ".key", "-out",
           dir + "/" + name + ".pem", "-days", "2", "-subj", "/CN=" + name});
}
void makeSigned(const std::string& dir, const std::string& name, const std::string& ca) {
  const std::string base = dir + "/" + name;
  openssl({"req", "-newkey", "rsa:2048", "-nodes", "-keyout", base + ".key", "-out", base + ".csr", "-subj", "/CN=" + name});
  openssl({"x509", "-req", "-in", base + ".csr", "-CA", dir + "/" + ca + ".pem", "-CAkey", dir + "/" + ca + ".key",
           "-CAcreateserial", "-out", base + ".pem", "-days", "2"});
}

class PacsDimseTls : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
    if (::access(kOpenssl, X_OK) != 0) GTEST_SKIP() << kOpenssl << " is not installed (scripts/setup installs openssl)";
    pacstest::ensureQtApplication();
    dir_ = pacstest::scratchFolder("dimse-tls-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    makeCa(dir_, "ca");
    makeCa(dir_, "other-ca");
    makeSigned(dir_, "server", "ca");
    makeSigned(dir_, "client", "ca");
    makeSigned(dir_, "stranger", "other-ca");
    series_ = pacstest::phantomSeries("dimse-tls-source", {32, 30, 6}, {});
    server_ = std::make_unique<OrthancServer>(
        pacstest::scratchFolder("orthanc-dimse-tls"), pacstest::seededStorage("dimse-tls", {series_}),
        "\"DicomTlsEnabled\": true, \"DicomTlsCertificate\": \"" + dir_ + "/server.pem\", \"DicomTlsPrivateKey\": \"" + dir_ +
            "/server.key\", \"DicomTlsTrustedCertificates\": \"" + dir_ + "/ca.pem\", \"DicomTlsRemoteCertificateRequired\": true");
  }

  // A servers file with one DIMSE server "tls"; `tls` is the "tls" object's text, "" for none.
  std::string serversFile(const std::string& name, const std::string& tls) const {
    const std::string path = dir_ + "/" + name + ".json";
    std::ofstream(path) << "{\"servers\": [{\"name\": \"tls\", \"dimse\": {\"host\": \"127.0.0.1\", \"port\": "
                        << server_->dicomPort() << ", \"called-aet\": \"" << OrthancServer::kAet << "\", \"calling-aet\": \""
                        << OrthancServer::kCallingAet << "\"" << (tls.empty() ? "" : ", \"tls\": " + tls) << "}}]}";
    return path;
  }
  // Relative names: read beside the servers file.
  std::string trusting(const std::string& ca, const std::string& client) const {
    return serversFile(ca + "-" + client, "{\"ca\": \"" + ca + ".pem\", \"cert\": \"" + client + ".pem\", \"key\": \"" + client + ".key\"}");
  }

  static void expectOneError(const ProcessResult& r, const std::string& mentions) {
    ASSERT_TRUE(testsupport::exitedInTime(r));
    EXPECT_NE(r.exitCode, 0);
    const auto errors = testsupport::linesStartingWith(r.err, "error: ");
    ASSERT_EQ(errors.size(), 1u) << r.err;
    EXPECT_NE(errors[0].find(mentions), std::string::npos) << errors[0];
    EXPECT_TRUE(r.out.empty()) << r.out;
  }

  std::string dir_;
  pacstest::WrittenSeries series_;
  std::unique_ptr<OrthancServer> server_;
};

TEST_F(PacsDimseTls, EchoQueryStoreAndRetrieveOverTls) {
  const std::string servers = trusting("ca", "client");
  ProcessResult r = testsupport::runCli({"pacs", "echo", "--servers", servers, "--server", "tls"});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;

  r = testsupport::runCli({"pacs", "series", "--servers", servers, "--server", "tls", "--study", series_.studyUid, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonArray found = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object().value("series").toArray();
  ASSERT_EQ(found.size(), 1) << r.out;
  EXPECT_EQ(found[0].toObject().value("uid").toString().toStdString(), series_.seriesUid);
  EXPECT_EQ(found[0].toObject().value("images").toInt(), int(series_.files.size()));

  const std::string out = pacstest::scratchFolder("dimse-tls-get");
  r = testsupport::runCli({"pacs", "get", "--servers", servers, "--server", "tls", "--series", series_.seriesUid, "--out", out});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(pacstest::voxelIdentical(*pacstest::loadOnlySeries(out), *pacstest::loadOnlySeries(series_.folder)));

  // C-STORE: a series the server did not have is found by a query afterwards.
  phantom::SeriesOptions other;
  other.patientId = "TLS-STORE";
  const auto stored = pacstest::phantomSeries("dimse-tls-store", {16, 16, 2}, other);
  std::vector<std::string> args = {"pacs", "store", "--servers", servers, "--server", "tls"};
  args.insert(args.end(), stored.files.begin(), stored.files.end());
  r = testsupport::runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = testsupport::runCli({"pacs", "series", "--servers", servers, "--server", "tls", "--study", stored.studyUid, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const QJsonArray after = QJsonDocument::fromJson(QByteArray::fromStdString(r.out)).object().value("series").toArray();
  ASSERT_EQ(after.size(), 1) << r.out;
  EXPECT_EQ(after[0].toObject().value("uid").toString().toStdString(), stored.seriesUid);
}

TEST_F(PacsDimseTls, ServerCertificateFromAnotherCaIsRefused) {
  expectOneError(testsupport::runCli({"pacs", "echo", "--servers", trusting("other-ca", "client"), "--server", "tls"}),
                 "TLS connection with server 'tls'");
  // "verify": false is what lets the same server through (testing only, docs/pacs.md).
  const ProcessResult r = testsupport::runCli({"pacs", "echo", "--servers",
                                               serversFile("unverified", "{\"ca\": \"other-ca.pem\", \"cert\": \"client.pem\", "
                                                                         "\"key\": \"client.key\", \"verify\": false}"),
                                               "--server", "tls"});
  ASSERT_TRUE(testsupport::exitedInTime(r));
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST_F(PacsDimseTls, ClientCertificateTheServerDoesNotTrustIsRefused) {
  expectOneError(testsupport::runCli({"pacs", "echo", "--servers", trusting("ca", "stranger"), "--server", "tls"}),
                 "does the server trust \"cert\" '" + dir_ + "/stranger.pem'");
}

TEST_F(PacsDimseTls, PlainDimseToTheTlsPortFailsWithinTheTimeout) {
  expectOneError(testsupport::runCli({"pacs", "echo", "--servers", serversFile("plain", ""), "--server", "tls", "--timeout", "3"},
                                     {20}),
                 "tls");
}

TEST_F(PacsDimseTls, UnreadableCertificateFileIsNamed) {
  expectOneError(testsupport::runCli({"pacs", "echo", "--servers", serversFile("missing", "{\"ca\": \"nowhere.pem\"}"),
                                      "--server", "tls"}),
                 "nowhere.pem");
}

}  // namespace
