#include "markups/markups_file.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>

#include "markups/json_file.h"

namespace markups {
namespace {

// The schema Slicer 5 writes and reads for markups files.
const char* kSchema =
    "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/"
    "Schema/markups-schema-v1.0.3.json#";
constexpr qint64 kMaxFileBytes = 64 << 20;

// A problem with the content; the public functions add the file's name.
using Invalid = JsonFileError;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw MarkupsError("markups file " + path + ": " + what);
}

bool finite(const core::Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

QJsonObject controlPoint(int id, const std::string& label, const core::Vec3& p, const std::string& description) {
  QJsonObject o;
  o["id"] = QString::number(id);
  o["label"] = QString::fromStdString(label);
  o["description"] = QString::fromStdString(description);
  o["associatedNodeID"] = "";
  o["position"] = QJsonArray{p.x, p.y, p.z};
  o["orientation"] = QJsonArray{-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0};
  o["selected"] = true;
  o["locked"] = false;
  o["visibility"] = true;
  o["positionStatus"] = "defined";
  return o;
}

QJsonObject node(const char* type, const std::string& name, const QJsonArray& points) {
  QJsonObject n;
  n["type"] = type;
  if (!name.empty()) n["name"] = QString::fromStdString(name);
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

// A named markup's points, labelled name-1, name-2, ... with ids counted across the file.
template <class Points>
QJsonArray namedPoints(const std::string& name, const Points& points, int& id) {
  QJsonArray out;
  int i = 0;
  for (const core::Vec3& p : points) out.append(controlPoint(id++, name + "-" + std::to_string(++i), p, ""));
  return out;
}

void check(const Document& d) {
  for (const Point& p : d.points)
    if (!finite(p.positionLps)) throw Invalid("point " + p.label + " has a non-finite coordinate");
  for (const Line& l : d.lines)
    for (const core::Vec3& p : l.pointsLps)
      if (!finite(p)) throw Invalid("line " + l.name + " has a non-finite coordinate");
  for (const Angle& a : d.angles)
    for (const core::Vec3& p : a.pointsLps)
      if (!finite(p)) throw Invalid("angle " + a.name + " has a non-finite coordinate");
  for (const Curve& c : d.curves) {
    if (c.pointsLps.size() < 2) throw Invalid("a curve needs at least two points");
    for (const core::Vec3& p : c.pointsLps)
      if (!finite(p)) throw Invalid("curve " + c.name + " has a non-finite coordinate");
  }
}

struct ReadPoint {
  core::Vec3 positionLps;
  std::string label, description;
};

// One node's defined control points in LPS mm.
std::vector<ReadPoint> readPoints(const QJsonObject& n, const std::string& where) {
  const QString system = n.value("coordinateSystem").toString("LPS");
  if (system != "LPS" && system != "RAS")
    throw Invalid(where + " is in the '" + system.toStdString() +
                  "' coordinate system, which cannot be converted to LPS (only LPS and RAS)");
  const QString units = n.value("coordinateUnits").toString("mm");
  if (units != "mm" && units != "um") throw Invalid(where + " has an unknown coordinate unit '" + units.toStdString() + "'");
  const double scale = units == "um" ? 1e-3 : 1.0;
  const double flip = system == "RAS" ? -1.0 : 1.0;
  if (!n.value("controlPoints").isArray()) throw Invalid(where + " has no \"controlPoints\" array");
  std::vector<ReadPoint> out;
  int index = 0;
  for (const QJsonValue& pv : n.value("controlPoints").toArray()) {
    ++index;
    const QJsonObject p = pv.toObject();
    if (p.value("positionStatus").toString() == "missing") continue;
    const QJsonArray xyz = p.value("position").toArray();
    if (!p.value("position").isArray() || xyz.size() != 3 || !xyz[0].isDouble() || !xyz[1].isDouble() ||
        !xyz[2].isDouble())
      throw Invalid(where + ": control point " + std::to_string(index) + " needs a position of three numbers");
    ReadPoint r;
    r.positionLps = {flip * scale * xyz[0].toDouble(), flip * scale * xyz[1].toDouble(), scale * xyz[2].toDouble()};
    if (!finite(r.positionLps))
      throw Invalid(where + ": control point " + std::to_string(index) + " has a non-finite coordinate");
    r.label = p.value("label").toString().toStdString();
    r.description = p.value("description").toString().toStdString();
    out.push_back(r);
  }
  return out;
}

Document parse(const QJsonDocument& doc, OtherNodes other) {
  const QJsonObject root = doc.object();
  if (!doc.isObject() || !root.value("markups").isArray())
    throw Invalid("not a Slicer markups file (no \"markups\" array)");
  if (root.contains("@schema") && !root.value("@schema").toString().contains("markups-schema"))
    throw Invalid("not a Slicer markups file (its \"@schema\" is not the markups schema)");
  Document out;
  const QJsonObject provenance = root.value("provenance").toObject();
  out.provenance = {provenance.value("patient_id").toString().toStdString(),
                    provenance.value("patient_name").toString().toStdString(),
                    provenance.value("study_uid").toString().toStdString(),
                    provenance.value("frame_of_reference_uid").toString().toStdString()};
  const std::string frame = out.provenance.frameOfReferenceUid;
  int nodeNumber = 0;
  for (const QJsonValue& value : root.value("markups").toArray()) {
    const QJsonObject n = value.toObject();
    const std::string type = n.value("type").toString().toStdString();
    const std::string where = "markup " + std::to_string(++nodeNumber) + " (" + type + ")";
    const bool known = type == "Fiducial" || type == "Line" || type == "Angle" || type == "Curve";
    if (!known && other == OtherNodes::Skip) continue;
    if (!known) throw Invalid(where + " is of a type Sightline does not read (Fiducial, Line, Angle, Curve)");
    const std::vector<ReadPoint> points = readPoints(n, where);
    const std::string name = n.value("name").toString().toStdString();
    const auto count = [&](size_t wanted) {
      if (points.size() != wanted)
        throw Invalid(where + " has " + std::to_string(points.size()) + " points, not " + std::to_string(wanted));
    };
    if (type == "Fiducial") {
      for (const ReadPoint& p : points) out.points.push_back({p.label, p.positionLps, p.description, frame});
    } else if (type == "Line") {
      count(2);
      out.lines.push_back({name.empty() ? "L-" + std::to_string(out.lines.size() + 1) : name,
                           {points[0].positionLps, points[1].positionLps}, frame});
    } else if (type == "Angle") {
      count(3);
      out.angles.push_back({name.empty() ? "A-" + std::to_string(out.angles.size() + 1) : name,
                            {points[0].positionLps, points[1].positionLps, points[2].positionLps}, frame});
    } else {
      if (points.size() < 2)
        throw Invalid(where + " has " + std::to_string(points.size()) + " points; a curve needs at least two points");
      Curve c;
      c.frameOfReferenceUid = frame;
      if (!name.empty()) c.name = name;
      for (const ReadPoint& p : points) c.pointsLps.push_back(p.positionLps);
      out.curves.push_back(c);
    }
  }
  return out;
}

}  // namespace

std::string markupsJson(const Document& d) {
  QJsonArray nodes;
  int id = 1;
  if (!d.points.empty()) {
    QJsonArray points;
    for (const Point& p : d.points) points.append(controlPoint(id++, p.label, p.positionLps, p.description));
    nodes.append(node("Fiducial", "", points));
  }
  for (const Line& line : d.lines) {
    QJsonObject n = node("Line", line.name, namedPoints(line.name, line.pointsLps, id));
    n["measurements"] = measurement("length", line.lengthMm(), "mm");
    nodes.append(n);
  }
  for (const Angle& angle : d.angles) {
    QJsonObject n = node("Angle", angle.name, namedPoints(angle.name, angle.pointsLps, id));
    n["measurements"] = measurement("angle", angle.angleDeg(), "deg");
    nodes.append(n);
  }
  for (const Curve& curve : d.curves) {
    QJsonObject n = node("Curve", curve.name, namedPoints(curve.name, curve.pointsLps, id));
    n["measurements"] = measurement("length", curve.lengthMm(), "mm");
    nodes.append(n);
  }
  QJsonObject root;
  root["@schema"] = kSchema;
  root["markups"] = nodes;
  if (!d.provenance.empty()) {
    QJsonObject p;
    p["patient_id"] = QString::fromStdString(d.provenance.patientId);
    p["patient_name"] = QString::fromStdString(d.provenance.patientName);
    p["study_uid"] = QString::fromStdString(d.provenance.studyUid);
    p["frame_of_reference_uid"] = QString::fromStdString(d.provenance.frameOfReferenceUid);
    root["provenance"] = p;
  }
  return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

void writeMarkupsFile(const std::string& path, const Document& document) {
  try {
    check(document);
  } catch (const Invalid& e) {
    fail(path, std::string("not written: ") + e.what());
  }
  const std::string json = markupsJson(document);
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly) || file.write(json.data(), qint64(json.size())) != qint64(json.size()) ||
      !file.commit())
    fail(path, "cannot be written: " + file.errorString().toStdString());
}

Document readMarkupsFile(const std::string& path, OtherNodes other) {
  try {
    return parse(readJsonFile(path, kMaxFileBytes,
                              [](qint64 bytes) {
                                return "is too large (" + std::to_string(bytes) + " bytes, at most 64 MiB)";
                              }),
                 other);
  } catch (const Invalid& e) {
    fail(path, e.what());
  }
}

}  // namespace markups
