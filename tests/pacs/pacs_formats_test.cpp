// The parts of pacs/ that read untrusted or user-written text, against inputs built here
// with a known answer: the multipart parser (parts equal the ones the body was built
// from, however the body is split into chunks), QIDO-RS JSON (PS3.18 F.2 form), the
// SOP Instance UID of a phantom file, the servers file (the issue's exact form), password
// sources, and the retrieve folder's naming and cleanup.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pacs/dicom_meta.h"
#include "pacs/multipart.h"
#include "pacs/password.h"
#include "pacs/qido_json.h"
#include "pacs/retrieve_folder.h"
#include "pacs/servers_file.h"
#include "tests/pacs/pacs_fixture.h"

namespace fs = std::filesystem;

namespace {

std::string body(const std::string& boundary, const std::vector<std::string>& parts, bool close = true) {
  std::string b = "preamble to ignore\r\n";
  for (const auto& p : parts) b += "--" + boundary + "\r\nContent-Type: application/dicom\r\n\r\n" + p + "\r\n";
  if (close) b += "--" + boundary + "--\r\nepilogue";
  return b;
}

std::vector<std::string> parse(const std::string& boundary, const std::string& bytes, size_t chunk, bool finish = true) {
  std::vector<std::string> out;
  pacs::MultipartParser parser(boundary, [&](const std::string& headers, std::string&& part) {
    EXPECT_EQ(headers, "Content-Type: application/dicom");
    out.push_back(std::move(part));
  });
  for (size_t at = 0; at < bytes.size(); at += chunk) parser.feed(bytes.data() + at, std::min(chunk, bytes.size() - at));
  if (finish) parser.finish();
  return out;
}

TEST(Multipart, PartsEqualWhatWasSentForEveryChunkSize) {
  const std::string boundary = "b0und-ary";
  // Bytes that look like delimiters without being one, NULs, CRLFs, and an empty part.
  const std::vector<std::string> parts = {std::string("DICM\0\0\r\n--b0und\r\n-b0und-ary", 26), "", "\r\n\r\n--", std::string(3000, 'x')};
  const std::string bytes = body(boundary, parts);
  for (size_t chunk : {size_t(1), size_t(2), size_t(3), size_t(7), size_t(64), size_t(1000), bytes.size()}) {
    EXPECT_EQ(parse(boundary, bytes, chunk), parts) << "chunk " << chunk;
  }
}

TEST(Multipart, TruncatedBodyIsAnErrorAfterTheCompleteParts) {
  // Without the close delimiter the last part may be cut short: only "one" is complete.
  const std::string bytes = body("B", {"one", "two"}, false);
  EXPECT_THROW(parse("B", bytes, 5), pacs::MalformedMultipart);
  EXPECT_EQ(parse("B", bytes, 5, false), std::vector<std::string>{"one"});
  const std::string cut = bytes.substr(0, bytes.find("two") + 2);  // in the middle of a part
  EXPECT_EQ(parse("B", cut, 4, false), std::vector<std::string>{"one"});
  EXPECT_THROW(parse("B", cut, 4), pacs::MalformedMultipart);
}

TEST(Multipart, GarbageIsRejected) {
  EXPECT_THROW(parse("B", std::string(70000, 'z'), 100), pacs::MalformedMultipart);  // no delimiter
  EXPECT_THROW(parse("B", "--B junk\r\n\r\nx\r\n--B--", 3), pacs::MalformedMultipart);
  EXPECT_THROW(pacs::MultipartParser("", {}), pacs::MalformedMultipart);
}

TEST(Multipart, BoundaryFromContentType) {
  EXPECT_EQ(pacs::multipartBoundary("multipart/related; type=\"application/dicom\"; boundary=abc"), "abc");
  EXPECT_EQ(pacs::multipartBoundary("Multipart/Related;BOUNDARY=\"a b;c\";type=x"), "a b;c");
  EXPECT_EQ(pacs::multipartBoundary("multipart/related; boundary=abc ; type=x"), "abc");
  EXPECT_EQ(pacs::multipartBoundary("application/dicom; boundary=abc"), "");
  EXPECT_EQ(pacs::multipartBoundary("multipart/related; type=\"application/dicom\""), "");
  EXPECT_EQ(pacs::multipartBoundary("multipart/related; boundary=\"unclosed"), "");
}

TEST(QidoJson, StudiesAndSeriesAsPs3_18DescribesThem) {
  const std::string studies = R"([{
    "0020000D": {"vr": "UI", "Value": ["1.2.3"]},
    "00100010": {"vr": "PN", "Value": [{"Alphabetic": "Doe^Jane"}]},
    "00100020": {"vr": "LO", "Value": ["PAT-A"]},
    "00080020": {"vr": "DA", "Value": ["20261214"]},
    "00081030": {"vr": "LO"},
    "00080061": {"vr": "CS", "Value": ["CT", "SR"]},
    "00201206": {"vr": "IS", "Value": [2]},
    "00201208": {"vr": "IS", "Value": ["18"]}}])";
  const auto s = pacs::readQidoStudies(studies);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].uid, "1.2.3");
  EXPECT_EQ(s[0].patientName, "Doe^Jane");
  EXPECT_EQ(s[0].patientId, "PAT-A");
  EXPECT_EQ(s[0].date, "20261214");
  EXPECT_EQ(s[0].description, "");
  EXPECT_EQ(s[0].modalities, (std::vector<std::string>{"CT", "SR"}));
  EXPECT_EQ(s[0].series, 2);
  EXPECT_EQ(s[0].images, 18);
  const auto se = pacs::readQidoSeries(R"([{"0020000E": {"vr": "UI", "Value": ["1.2.3.4"]}, "00200011": {"vr": "IS", "Value": [7]}}])");
  ASSERT_EQ(se.size(), 1u);
  EXPECT_EQ(se[0].uid, "1.2.3.4");
  EXPECT_EQ(se[0].number, 7);
  EXPECT_EQ(se[0].images, -1);
  EXPECT_TRUE(pacs::readQidoStudies("").empty());  // 204 No Content
}

TEST(QidoJson, MalformedAnswersThrow) {
  for (const char* bad : {"{", "{}", "[1]", R"([{"0020000D": 5}])", R"([{"0020000D": {"Value": "1.2"}}])",
                          R"([{"0020000D": {"Value": [1.5]}}])", R"([{"00100010": {"Value": ["x"]}}])",
                          R"([{"0020000D": {"Value": ["1"]}, "00201206": {"Value": ["many"]}}])",
                          R"([{"0020000D": {"Value": ["1"]}, "00201206": {"Value": [1e300]}}])"}) {
    EXPECT_THROW(pacs::readQidoStudies(bad), pacs::MalformedQidoJson) << bad;
  }
}

TEST(DicomMeta, SopInstanceUidOfAPhantomFile) {
  phantom::SeriesOptions o;
  const auto s = pacstest::phantomSeries("formats-meta", {8, 8, 2}, o);
  std::ifstream in(s.files[0], std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const std::string uid = pacs::mediaStorageSopInstanceUid(bytes.str());
  EXPECT_EQ(uid, pacstest::attribute(s.files[0], core::tag::SOPInstanceUID));
  EXPECT_EQ(pacs::mediaStorageSopInstanceUid(bytes.str().substr(0, 140)), "");
  EXPECT_EQ(pacs::mediaStorageSopInstanceUid("not dicom"), "");
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = pacstest::scratchFolder("formats-servers-" + name) + "/servers.json";
  std::ofstream(path) << text;
  return path;
}

TEST(ServersFile, TheDocumentedFormReads) {
  const auto servers = pacs::readServersFile(writeFile("ok", R"({"servers": [
     {"name": "web", "dicomweb": "http://host:8042/dicom-web", "user": "clinician", "password-env": "VAR"},
     {"name": "dimse", "dimse": {"host": "host", "port": 4242, "called-aet": "PACS", "calling-aet": "SIGHTLINE"}}
   ]})"));
  ASSERT_EQ(servers.size(), 2u);
  EXPECT_EQ(servers[0].dicomweb, "http://host:8042/dicom-web");
  EXPECT_EQ(servers[0].user, "clinician");
  EXPECT_EQ(servers[0].passwordEnv, "VAR");
  EXPECT_FALSE(servers[0].dimse);
  ASSERT_TRUE(servers[1].dimse);
  EXPECT_EQ(servers[1].dimse->host, "host");
  EXPECT_EQ(servers[1].dimse->port, 4242);
  EXPECT_EQ(servers[1].dimse->calledAet, "PACS");
  EXPECT_EQ(servers[1].dimse->callingAet, "SIGHTLINE");
  EXPECT_EQ(&pacs::findServer(servers, "dimse"), &servers[1]);
  EXPECT_THROW(pacs::findServer(servers, "other"), std::runtime_error);
}

TEST(ServersFile, MistakesAreErrors) {
  for (const char* bad : {"[]", R"({"servers": [{"dicomweb": "http://h"}]})",
                          R"({"servers": [{"name": "a", "dicomweb": "http://h", "password": "x"}]})",
                          R"({"servers": [{"name": "a"}]})",
                          R"({"servers": [{"name": "a", "dicomweb": "http://h", "dimse": {"host": "h", "called-aet": "P"}}]})",
                          R"({"servers": [{"name": "a", "dicomweb": "http://h"}, {"name": "a", "dicomweb": "http://g"}]})",
                          R"({"servers": [{"name": "a", "dimse": {"host": "h", "called-aet": "P", "port": 70000}}]})",
                          R"({"servers": [{"name": "a", "dimse": {"host": "h", "called-aet": "SEVENTEEN-CHARSXX"}}]})",
                          R"({"servers": [{"name": "a", "dicomweb": "http://u:pw@h/dicom-web"}]})",
                          R"({"servers": [{"name": "a", "dicomweb": "ftp://h"}]})"}) {
    EXPECT_THROW(pacs::readServersFile(writeFile("bad", bad)), std::runtime_error) << bad;
  }
  EXPECT_THROW(pacs::readServersFile("/nonexistent/servers.json"), std::runtime_error);
}

TEST(ServersFile, DimseTlsKeysRead) {
  const std::string path = writeFile("tls", R"({"servers": [
     {"name": "tls", "dimse": {"host": "h", "port": 2762, "called-aet": "PACS",
                               "tls": {"ca": "ca.pem", "cert": "/etc/me.pem", "key": "me.key", "verify": true}}},
     {"name": "insecure", "dimse": {"host": "h", "called-aet": "PACS", "tls": {"verify": false}}},
     {"name": "plain", "dimse": {"host": "h", "called-aet": "PACS"}}
   ]})");
  const auto servers = pacs::readServersFile(path);
  ASSERT_EQ(servers.size(), 3u);
  const std::string folder = path.substr(0, path.rfind('/'));
  ASSERT_TRUE(servers[0].dimse->tls);
  EXPECT_EQ(servers[0].dimse->tls->ca, folder + "/ca.pem");  // relative: beside the servers file
  EXPECT_EQ(servers[0].dimse->tls->cert, "/etc/me.pem");
  EXPECT_EQ(servers[0].dimse->tls->key, folder + "/me.key");
  EXPECT_TRUE(servers[0].dimse->tls->verify);
  ASSERT_TRUE(servers[1].dimse->tls);
  EXPECT_FALSE(servers[1].dimse->tls->verify);
  EXPECT_TRUE(servers[1].dimse->tls->ca.empty());
  EXPECT_FALSE(servers[2].dimse->tls);
}

TEST(ServersFile, DimseTlsMistakesAreErrors) {
  for (const char* bad : {R"({"servers": [{"name": "a", "dimse": {"host": "h", "called-aet": "P", "tls": {"ca": "c", "verfy": false}}}]})",
                          R"({"servers": [{"name": "a", "dimse": {"host": "h", "called-aet": "P", "tsl": {"ca": "c"}}}]})",
                          R"({"servers": [{"name": "a", "dimse": {"host": "h", "called-aet": "P", "tls": true}}]})",
                          R"({"servers": [{"name": "a", "dimse": {"host": "h", "called-aet": "P", "tls": {}}}]})",
                          R"({"servers": [{"name": "a", "dimse": {"host": "h", "called-aet": "P", "tls": {"ca": "c", "cert": "x"}}}]})",
                          R"({"servers": [{"name": "a", "dimse": {"host": "h", "called-aet": "P", "tls": {"ca": "c", "verify": "yes"}}}]})"}) {
    EXPECT_THROW(pacs::readServersFile(writeFile("bad-tls", bad)), std::runtime_error) << bad;
  }
  try {
    pacs::readServersFile(writeFile("bad-tls-key", R"({"servers": [{"name": "a", "dimse": {"host": "h", "called-aet": "P", "tls": {"ca": "c", "verfy": false}}}]})"));
    FAIL() << "a misspelt key was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key \"verfy\""), std::string::npos) << e.what();
  }
}

TEST(ServersFile, DefaultPathFollowsXdg) {
  const char* saved = std::getenv("XDG_CONFIG_HOME");
  const std::string keep = saved ? saved : "";
  ::setenv("XDG_CONFIG_HOME", "/tmp/xdg", 1);
  EXPECT_EQ(pacs::defaultServersPath(), "/tmp/xdg/sightline/servers.json");
  ::unsetenv("XDG_CONFIG_HOME");
  EXPECT_EQ(pacs::defaultServersPath(), std::string(std::getenv("HOME")) + "/.config/sightline/servers.json");
  if (saved) ::setenv("XDG_CONFIG_HOME", keep.c_str(), 1);
}

TEST(Password, FromTheNamedVariableElseThePrompt) {
  pacs::Server s;
  s.name = "web";
  EXPECT_EQ(pacs::passwordFor(s, {}), "");  // no user, no password
  s.user = "clinician";
  s.passwordEnv = "SIGHTLINE_TEST_PASSWORD_SOURCE";
  ::setenv(s.passwordEnv.c_str(), "from-env", 1);
  EXPECT_EQ(pacs::passwordFor(s, [](const std::string&) { return std::string("from-prompt"); }), "from-env");
  ::unsetenv(s.passwordEnv.c_str());
  std::string asked;
  EXPECT_EQ(pacs::passwordFor(s, [&](const std::string& q) { asked = q; return std::string("from-prompt"); }), "from-prompt");
  EXPECT_NE(asked.find("clinician"), std::string::npos);
  try {
    pacs::passwordFor(s, {});
    ADD_FAILURE() << "no password and no prompt was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("SIGHTLINE_TEST_PASSWORD_SOURCE"), std::string::npos) << e.what();
  }
}

TEST(RetrieveFolder, UidsMustBeUidsBeforeTheyBecomeFileNames) {
  for (const char* bad : {"", "../../etc/passwd", "1..2", ".1", "1.", "1.2a", "1/2", "1.2.3.4.5.6.7.8.9.10.11.12.13.14.15.16.17.18.19.20.21.22.23.24.25.26.27"}) {
    EXPECT_FALSE(pacs::RetrieveFolder::isValidUid(bad)) << bad;
  }
  EXPECT_TRUE(pacs::RetrieveFolder::isValidUid("1.2.840.10008.5.1.4.1.1.2"));
}

TEST(RetrieveFolder, CompleteFilesOnlyUnderFinalNames) {
  const std::string dir = pacstest::scratchFolder("formats-folder");
  std::ofstream(dir + "/1.2.3.dcm.partial") << "left by a crash";
  std::ofstream(dir + "/1.2.4.dcm") << "complete earlier";
  pacs::RetrieveFolder folder(dir);
  EXPECT_FALSE(fs::exists(dir + "/1.2.3.dcm.partial"));
  EXPECT_TRUE(folder.has("1.2.4"));
  EXPECT_FALSE(folder.add("1.2.4", [](const std::string&) { ADD_FAILURE() << "rewrote a present image"; }));
  EXPECT_THROW(folder.add("1.2.5", [](const std::string& temp) {
    std::ofstream(temp) << "half";
    throw std::runtime_error("disk full");
  }), std::runtime_error);
  EXPECT_EQ(pacstest::filesEndingWith(dir, ".partial"), 0);
  EXPECT_FALSE(fs::exists(dir + "/1.2.5.dcm"));
  EXPECT_TRUE(folder.add("1.2.6", [](const std::string& temp) { std::ofstream(temp) << "whole"; }));
  EXPECT_EQ(folder.count(), 2);
  EXPECT_THROW(folder.add("../x", [](const std::string&) {}), std::runtime_error);
}

}  // namespace
