#include "pacs/qido_json.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace pacs {

namespace {

QJsonArray datasets(const std::string& json) {
  if (json.empty()) return {};  // Orthanc answers 204 with no body when nothing matches
  QJsonParseError err{};
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json), &err);
  if (err.error != QJsonParseError::NoError) throw MalformedQidoJson("QIDO-RS answer is not JSON: " + err.errorString().toStdString());
  if (!doc.isArray()) throw MalformedQidoJson("QIDO-RS answer is not a JSON array");
  return doc.array();
}

// The Value array of a tag, or an empty one when absent ("vr" only) or null.
QJsonArray values(const QJsonObject& ds, const char* tag) {
  const QJsonValue attr = ds.value(tag);
  if (attr.isUndefined() || attr.isNull()) return {};
  if (!attr.isObject()) throw MalformedQidoJson(std::string("QIDO-RS attribute ") + tag + " is not an object");
  const QJsonValue v = attr.toObject().value("Value");
  if (v.isUndefined() || v.isNull()) return {};
  if (!v.isArray()) throw MalformedQidoJson(std::string("QIDO-RS attribute ") + tag + " has a Value that is not an array");
  return v.toArray();
}

std::string stringOf(const QJsonValue& v, const char* tag) {
  if (v.isString()) return v.toString().toStdString();
  if (v.isObject()) return v.toObject().value("Alphabetic").toString().toStdString();  // PN
  if (v.isNull()) return {};
  throw MalformedQidoJson(std::string("QIDO-RS attribute ") + tag + " holds a value that is not a string");
}

std::string text(const QJsonObject& ds, const char* tag) {
  const QJsonArray v = values(ds, tag);
  return v.isEmpty() ? std::string() : stringOf(v.at(0), tag);
}

int integer(const QJsonObject& ds, const char* tag) {
  const QJsonArray v = values(ds, tag);
  if (v.isEmpty()) return -1;
  double x;
  if (v.at(0).isDouble()) {
    x = v.at(0).toDouble();
  } else if (v.at(0).isString()) {
    bool ok = false;
    x = v.at(0).toString().trimmed().toDouble(&ok);
    if (!ok) throw MalformedQidoJson(std::string("QIDO-RS attribute ") + tag + " is not a number");
  } else {
    throw MalformedQidoJson(std::string("QIDO-RS attribute ") + tag + " is not a number");
  }
  if (!std::isfinite(x) || x < -1e9 || x > 1e9 || x != std::floor(x)) {
    throw MalformedQidoJson(std::string("QIDO-RS attribute ") + tag + " is not an integer");
  }
  return int(x);
}

template <class Record>
void checked(const Record& r) {
  try {
    checkAnswer(r);
  } catch (const InvalidAnswer& e) {
    throw MalformedQidoJson(std::string("QIDO-RS answer: ") + e.what());
  }
}

QJsonObject dataset(const QJsonValue& v) {
  if (!v.isObject()) throw MalformedQidoJson("QIDO-RS answer holds an entry that is not an object");
  return v.toObject();
}

}  // namespace

std::vector<StudyRecord> readQidoStudies(const std::string& json) {
  std::vector<StudyRecord> out;
  for (const QJsonValue& v : datasets(json)) {
    const QJsonObject ds = dataset(v);
    StudyRecord s;
    s.uid = text(ds, "0020000D");
    if (s.uid.empty()) throw MalformedQidoJson("QIDO-RS study without a StudyInstanceUID");
    s.patientName = text(ds, "00100010");
    s.patientId = text(ds, "00100020");
    s.date = text(ds, "00080020");
    s.description = text(ds, "00081030");
    s.accession = text(ds, "00080050");
    for (const QJsonValue& m : values(ds, "00080061")) s.modalities.push_back(stringOf(m, "00080061"));
    s.series = integer(ds, "00201206");
    s.images = integer(ds, "00201208");
    checked(s);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<SeriesRecord> readQidoSeries(const std::string& json) {
  std::vector<SeriesRecord> out;
  for (const QJsonValue& v : datasets(json)) {
    const QJsonObject ds = dataset(v);
    SeriesRecord s;
    s.studyUid = text(ds, "0020000D");
    s.uid = text(ds, "0020000E");
    if (s.uid.empty()) throw MalformedQidoJson("QIDO-RS series without a SeriesInstanceUID");
    s.modality = text(ds, "00080060");
    s.description = text(ds, "0008103E");
    s.number = integer(ds, "00200011");
    s.images = integer(ds, "00201209");
    checked(s);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace pacs
