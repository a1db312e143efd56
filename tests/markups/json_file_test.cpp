// The guarded JSON-file read (markups/json_file.h) that the markups, transfer-function and
// rays files share: each refusal gives the text users see today ("does not exist", "is not a
// regular file", the reader's own too-large text with the file's real size, "invalid JSON:
// <reason>"), a FIFO is refused without being opened (no hang), and a file at the cap reads.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>

#include <filesystem>
#include <string>

#include "markups/json_file.h"

namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const auto dir = fs::path(SIGHTLINE_BINARY_DIR) / "json-file-test-scratch";
  fs::create_directories(dir);
  fs::remove(dir / name);
  return (dir / name).string();
}

std::string writeText(const std::string& name, const QByteArray& text) {
  const std::string path = scratch(name);
  QFile f(QString::fromStdString(path));
  EXPECT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  EXPECT_EQ(f.write(text), text.size());
  return path;
}

std::string tooLarge(qint64 bytes) { return "is too large (" + std::to_string(bytes) + " bytes)"; }

// The refusal's text, or "" when the file reads.
std::string refusal(const std::string& path, qint64 maxBytes = 1 << 20) {
  try {
    markups::readJsonFile(path, maxBytes, tooLarge);
    return "";
  } catch (const markups::JsonFileError& e) {
    return e.what();
  }
}

TEST(JsonFile, ReadsTheDocument) {
  const QJsonDocument doc = markups::readJsonFile(writeText("ok.json", R"({"a": [1, 2.5], "b": "x"})"), 1 << 20, tooLarge);
  ASSERT_TRUE(doc.isObject());
  EXPECT_EQ(doc.object().value("a").toArray().at(1).toDouble(), 2.5);
  EXPECT_EQ(doc.object().value("b").toString(), "x");
}

TEST(JsonFile, RefusesWhatIsNotARegularFile) {
  EXPECT_EQ(refusal(scratch("absent.json")), "does not exist");
  const std::string folder = scratch("folder.json");
  fs::create_directories(folder);
  EXPECT_EQ(refusal(folder), "is not a regular file");
  // A FIFO with no writer would block an open() forever: it must be refused before that.
  const std::string fifo = scratch("fifo.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(refusal(fifo), "is not a regular file");
}

TEST(JsonFile, TheCapIsInclusiveAndTheTextIsTheReaders) {
  const QByteArray text = R"({"padding": "          "})";
  const std::string path = writeText("cap.json", text);
  EXPECT_EQ(refusal(path, text.size()), "");
  EXPECT_EQ(refusal(path, text.size() - 1), tooLarge(text.size()));
}

TEST(JsonFile, RefusesWhatIsNotJson) {
  for (const char* text : {"", "this is not JSON", R"({"a": NaN})", R"({"a": [1, 2)"}) {
    const std::string why = refusal(writeText("bad.json", text));
    EXPECT_EQ(why.rfind("invalid JSON: ", 0), 0u) << text << ": " << why;
    EXPECT_GT(why.size(), std::string("invalid JSON: ").size()) << "no reason given for " << text;
  }
  EXPECT_THROW(markups::parseJson("[1,"), markups::JsonFileError);
  EXPECT_TRUE(markups::parseJson("[1]").isArray());
}

}  // namespace
