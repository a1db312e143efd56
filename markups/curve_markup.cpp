#include "markups/curve_markup.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <cmath>
#include <stdexcept>

namespace markups {
namespace {

// The schema Slicer 5 writes and reads for markups files.
const char* kSchema =
    "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/"
    "Schema/markups-schema-v1.0.3.json#";
constexpr qint64 kMaxFileBytes = 16 << 20;

struct Invalid : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("curve markup " + path + ": " + what);
}

void checkCurve(const CurveMarkup& curve) {
  if (curve.pointsLps.size() < 2) throw Invalid("a curve needs at least two points");
  for (const picking::Vec3& p : curve.pointsLps)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Invalid("a point has a non-finite coordinate");
}

CurveMarkup parse(const QByteArray& bytes) {
  QJsonParseError err;
  const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
  if (doc.isNull()) throw Invalid("invalid JSON: " + err.errorString().toStdString());
  if (!doc.isObject() || !doc.object().value("markups").isArray())
    throw Invalid("not a markups file (no \"markups\" array)");
  for (const QJsonValue& nodeValue : doc.object().value("markups").toArray()) {
    const QJsonObject node = nodeValue.toObject();
    if (node.value("type").toString() != "Curve") continue;
    const QString system = node.value("coordinateSystem").toString("LPS");
    if (system != "LPS" && system != "RAS")
      throw Invalid("coordinate system '" + system.toStdString() + "' cannot be converted to LPS");
    const QString units = node.value("coordinateUnits").toString("mm");
    if (units != "mm" && units != "um") throw Invalid("unknown coordinate unit '" + units.toStdString() + "'");
    const double scale = units == "um" ? 1e-3 : 1.0;
    const double flip = system == "RAS" ? -1.0 : 1.0;
    if (!node.value("controlPoints").isArray()) throw Invalid("the curve has no \"controlPoints\" array");
    CurveMarkup curve;
    curve.name = node.value("name").toString("Trace").toStdString();
    int index = 0;
    for (const QJsonValue& pv : node.value("controlPoints").toArray()) {
      ++index;
      const QJsonObject p = pv.toObject();
      if (p.value("positionStatus").toString() == "missing") continue;
      const QJsonArray pos = p.value("position").toArray();
      if (!p.value("position").isArray() || pos.size() != 3 || !pos[0].isDouble() || !pos[1].isDouble() ||
          !pos[2].isDouble())
        throw Invalid("control point " + std::to_string(index) + " needs a position of three numbers");
      const picking::Vec3 q{flip * scale * pos[0].toDouble(), flip * scale * pos[1].toDouble(),
                            scale * pos[2].toDouble()};
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        throw Invalid("control point " + std::to_string(index) + " has a non-finite coordinate");
      curve.pointsLps.push_back(q);
    }
    checkCurve(curve);
    return curve;
  }
  throw Invalid("holds no Curve markup");
}

}  // namespace

std::string curveMarkupJson(const CurveMarkup& curve) {
  QJsonArray controlPoints;
  int id = 1;
  for (const picking::Vec3& p : curve.pointsLps) {
    QJsonObject point;
    point["id"] = QString::number(id);
    point["label"] = QString::fromStdString(curve.name) + "-" + QString::number(id++);
    point["position"] = QJsonArray{p.x, p.y, p.z};
    point["orientation"] = QJsonArray{-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0};
    point["selected"] = true;
    point["locked"] = false;
    point["visibility"] = true;
    point["positionStatus"] = "defined";
    controlPoints.append(point);
  }
  QJsonObject length;
  length["name"] = "length";
  length["enabled"] = true;
  length["value"] = picking::arcLength(curve.pointsLps);
  length["units"] = "mm";
  QJsonObject node;
  node["type"] = "Curve";
  node["name"] = QString::fromStdString(curve.name);
  node["coordinateSystem"] = "LPS";
  node["coordinateUnits"] = "mm";
  node["locked"] = false;
  node["labelFormat"] = "%N-%d";
  node["controlPoints"] = controlPoints;
  node["measurements"] = QJsonArray{length};
  QJsonObject root;
  root["@schema"] = kSchema;
  root["markups"] = QJsonArray{node};
  return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

void writeCurveMarkup(const std::string& path, const CurveMarkup& curve) {
  try {
    checkCurve(curve);
  } catch (const Invalid& e) {
    fail(path, std::string("not written: ") + e.what());
  }
  const std::string json = curveMarkupJson(curve);
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly) || file.write(json.data(), qint64(json.size())) != qint64(json.size()) ||
      !file.commit())
    fail(path, "cannot be written: " + file.errorString().toStdString());
}

CurveMarkup readCurveMarkup(const std::string& path) {
  const QString qpath = QString::fromStdString(path);
  const QFileInfo info(qpath);
  if (!info.exists()) fail(path, "does not exist");
  if (!info.isFile()) fail(path, "is not a regular file");
  if (info.size() > kMaxFileBytes) fail(path, "is too large (" + std::to_string(info.size()) + " bytes)");
  QFile file(qpath);
  if (!file.open(QIODevice::ReadOnly)) fail(path, "cannot be read: " + file.errorString().toStdString());
  try {
    return parse(file.read(kMaxFileBytes));
  } catch (const Invalid& e) {
    fail(path, e.what());
  }
}

}  // namespace markups
