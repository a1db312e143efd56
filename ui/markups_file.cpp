#include "ui/markups_file.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace ui {
namespace {

// The schema Slicer 5 writes and reads for markups files.
const char* kSchema =
    "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/"
    "Schema/markups-schema-v1.0.3.json#";
constexpr qint64 kMaxFileBytes = 64 * 1024 * 1024;

QJsonObject controlPoint(int id, const QString& label, const core::Vec3& p, const QString& description) {
  QJsonObject o;
  o["id"] = QString::number(id);
  o["label"] = label;
  o["description"] = description;
  o["associatedNodeID"] = "";
  o["position"] = QJsonArray{p.x, p.y, p.z};
  o["orientation"] = QJsonArray{-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0};
  o["selected"] = true;
  o["locked"] = false;
  o["visibility"] = true;
  o["positionStatus"] = "defined";
  return o;
}

QJsonObject node(const char* type, const QJsonArray& points) {
  QJsonObject n;
  n["type"] = type;
  n["coordinateSystem"] = "LPS";
  n["coordinateUnits"] = "mm";
  n["locked"] = false;
  n["labelFormat"] = "%N-%d";
  n["controlPoints"] = points;
  return n;
}

QJsonArray measurement(const char* name, double value, const char* units) {
  QJsonObject m;
  m["name"] = name;
  m["enabled"] = true;
  m["value"] = value;
  m["units"] = units;
  m["printFormat"] = "%-#4.4g%s";
  return QJsonArray{m};
}

[[noreturn]] void fail(const QString& path, const QString& what) {
  throw MarkupsError(QString("%1: %2").arg(path, what).toStdString());
}

}  // namespace

double lengthMm(const LineMarkup& line) { return norm(line.pointsLps[1] - line.pointsLps[0]); }

double angleDeg(const AngleMarkup& angle) {
  const core::Vec3 a = angle.pointsLps[0] - angle.pointsLps[1], b = angle.pointsLps[2] - angle.pointsLps[1];
  if (!(norm(a) > 0) || !(norm(b) > 0)) return 0;
  // atan2 of |a x b| and a . b stays accurate near 0 and 180 degrees, unlike acos.
  return std::atan2(norm(cross(a, b)), dot(a, b)) * 180.0 / M_PI;
}

QByteArray markupsJson(const Markups& m) {
  QJsonArray nodes;
  int id = 1;
  if (!m.points.empty()) {
    QJsonArray points;
    for (const MarkupPoint& p : m.points) points.append(controlPoint(id++, p.label, p.positionLps, p.description));
    nodes.append(node("Fiducial", points));
  }
  for (const LineMarkup& line : m.lines) {
    QJsonArray points;
    for (int i = 0; i < 2; ++i) points.append(controlPoint(id++, QString("%1-%2").arg(line.name).arg(i + 1), line.pointsLps[size_t(i)], ""));
    QJsonObject n = node("Line", points);
    n["name"] = line.name;
    n["measurements"] = measurement("length", lengthMm(line), "mm");
    nodes.append(n);
  }
  for (const AngleMarkup& angle : m.angles) {
    QJsonArray points;
    for (int i = 0; i < 3; ++i) points.append(controlPoint(id++, QString("%1-%2").arg(angle.name).arg(i + 1), angle.pointsLps[size_t(i)], ""));
    QJsonObject n = node("Angle", points);
    n["name"] = angle.name;
    n["measurements"] = measurement("angle", angleDeg(angle), "deg");
    nodes.append(n);
  }
  QJsonObject root;
  root["@schema"] = kSchema;
  root["markups"] = nodes;
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

bool writeMarkupsFile(const QString& path, const Markups& markups, QString* error) {
  QFile file(path);
  const QByteArray json = markupsJson(markups);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(json) != json.size()) {
    if (error) *error = QString("cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

Markups readMarkupsFile(const QString& path) {
  const QFileInfo info(path);
  if (!info.isFile()) fail(path, "not a file");
  if (info.size() > kMaxFileBytes) fail(path, "larger than a markups file can be (64 MiB)");
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) fail(path, "cannot be read: " + file.errorString());
  QJsonParseError parseError{};
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
  if (doc.isNull()) fail(path, "not JSON: " + parseError.errorString());
  const QJsonObject root = doc.object();
  if (!root.value("@schema").toString().contains("markups-schema") || !root.value("markups").isArray())
    fail(path, "not a Slicer markups file (no markups schema and list)");
  Markups out;
  int nodeNumber = 0;
  for (const QJsonValue& value : root.value("markups").toArray()) {
    ++nodeNumber;
    const QJsonObject n = value.toObject();
    const QString type = n.value("type").toString();
    const QString system = n.value("coordinateSystem").toString("LPS");
    if (system != "LPS" && system != "RAS")
      fail(path, QString("markup %1 is in the '%2' coordinate system (only LPS and RAS can be read)").arg(nodeNumber).arg(system));
    const double flip = system == "RAS" ? -1.0 : 1.0;
    std::vector<MarkupPoint> points;
    for (const QJsonValue& pv : n.value("controlPoints").toArray()) {
      const QJsonObject p = pv.toObject();
      const QJsonArray xyz = p.value("position").toArray();
      if (xyz.size() != 3) fail(path, QString("markup %1 has a control point without three coordinates").arg(nodeNumber));
      MarkupPoint point;
      for (int c = 0; c < 3; ++c) {
        if (!xyz[c].isDouble() || !std::isfinite(xyz[c].toDouble()))
          fail(path, QString("markup %1 has a control point with a coordinate that is not a number").arg(nodeNumber));
        point.positionLps[c] = xyz[c].toDouble() * (c < 2 ? flip : 1.0);
      }
      point.label = p.value("label").toString();
      point.description = p.value("description").toString();
      points.push_back(point);
    }
    const QString name = n.value("name").toString();
    if (type == "Fiducial") {
      out.points.insert(out.points.end(), points.begin(), points.end());
    } else if (type == "Line") {
      if (points.size() != 2) fail(path, QString("Line markup %1 has %2 points, not 2").arg(nodeNumber).arg(points.size()));
      out.lines.push_back({name.isEmpty() ? QString("L-%1").arg(out.lines.size() + 1) : name,
                           {points[0].positionLps, points[1].positionLps}});
    } else if (type == "Angle") {
      if (points.size() != 3) fail(path, QString("Angle markup %1 has %2 points, not 3").arg(nodeNumber).arg(points.size()));
      out.angles.push_back({name.isEmpty() ? QString("A-%1").arg(out.angles.size() + 1) : name,
                            {points[0].positionLps, points[1].positionLps, points[2].positionLps}});
    } else {
      fail(path, QString("markup %1 is a '%2' (Sightline reads Fiducial, Line and Angle)").arg(nodeNumber).arg(type));
    }
  }
  return out;
}

}  // namespace ui
