// cli::JsonWriter (app/cli/json_text.*), which writes `info --json` without Qt, against Qt's
// JSON as the peer: Qt's parser reads back every value, and Qt's writer, given the same
// document, writes the same text.
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <limits>
#include <string>

#include "cli/json_text.h"

namespace {

QJsonObject parsed(const std::string& text) {
  QJsonParseError err{};
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text), &err);
  EXPECT_EQ(err.error, QJsonParseError::NoError) << text;
  return doc.object();
}

TEST(JsonText, WritesWhatQtWritesForTheSameDocument) {
  cli::JsonWriter w;
  w.beginObject();
  w.key("a");
  w.beginArray();
  for (double x : {512.0, -1024.0, 0.5, 0.625, 2.36, -0.1, 1e-300}) w.value(x);
  w.endArray();
  w.key("b");
  w.beginObject();
  w.key("empty");
  w.beginArray();
  w.endArray();
  w.key("name");
  w.value("Müller^Hans \"quoted\" back\\slash");
  w.endObject();
  w.key("c");
  w.value(true);
  w.endObject();
  const QJsonObject qt{{"a", QJsonArray{512, -1024, 0.5, 0.625, 2.36, -0.1, 1e-300}},
                       {"b", QJsonObject{{"empty", QJsonArray{}}, {"name", "Müller^Hans \"quoted\" back\\slash"}}},
                       {"c", true}};
  EXPECT_EQ(w.text(), QJsonDocument(qt).toJson(QJsonDocument::Indented).toStdString());
  EXPECT_EQ(parsed(w.text()), qt);
}

// Header strings are untrusted bytes: control characters are escaped and invalid UTF-8
// becomes U+FFFD, exactly as QString::fromStdString reads the same bytes, so the text is
// always valid JSON; numbers JSON cannot hold become null.
TEST(JsonText, UntrustedBytesAndNonFiniteNumbersStayValidJson) {
  const std::string hostile = std::string("esc\x1b[2J bel\x07 nul") + '\0' + "tab\t nl\n bad\xff\xc3 over\xc0\xaf";
  cli::JsonWriter w;
  w.beginObject();
  w.key("s");
  w.value(hostile);
  w.key("n");
  w.beginArray();
  w.value(std::numeric_limits<double>::quiet_NaN());
  w.value(std::numeric_limits<double>::infinity());
  w.value(1e21);
  w.value(123456789.125);
  w.endArray();
  w.endObject();
  const QJsonObject o = parsed(w.text());
  EXPECT_EQ(o["s"].toString(), QString::fromStdString(hostile));
  const QJsonArray n = o["n"].toArray();
  EXPECT_TRUE(n[0].isNull());
  EXPECT_TRUE(n[1].isNull());
  EXPECT_EQ(n[2].toDouble(), 1e21);
  EXPECT_EQ(n[3].toDouble(), 123456789.125);
  for (char c : w.text()) EXPECT_FALSE(c != '\n' && static_cast<unsigned char>(c) < 0x20) << int(c);
}

}  // namespace
