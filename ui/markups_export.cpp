#include "ui/markups_export.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace ui {

namespace {
// The schema Slicer 5 writes and reads for markups files.
const char* kSchema =
    "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/"
    "Schema/markups-schema-v1.0.3.json#";
}  // namespace

QByteArray markupsJson(const std::vector<Markup>& points) {
  QJsonArray controlPoints;
  int id = 1;
  for (const Markup& m : points) {
    QJsonObject p;
    p["id"] = QString::number(id++);
    p["label"] = m.label;
    p["description"] = m.description;
    p["associatedNodeID"] = "";
    p["position"] = QJsonArray{m.positionLps.x, m.positionLps.y, m.positionLps.z};
    p["orientation"] = QJsonArray{-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0};
    p["selected"] = true;
    p["locked"] = false;
    p["visibility"] = true;
    p["positionStatus"] = "defined";
    controlPoints.append(p);
  }
  QJsonObject node;
  node["type"] = "Fiducial";
  node["coordinateSystem"] = "LPS";
  node["coordinateUnits"] = "mm";
  node["locked"] = false;
  node["labelFormat"] = "%N-%d";
  node["controlPoints"] = controlPoints;
  QJsonObject root;
  root["@schema"] = kSchema;
  root["markups"] = QJsonArray{node};
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

bool writeMarkups(const QString& path, const std::vector<Markup>& points, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
    if (error) *error = QString("cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  const QByteArray json = markupsJson(points);
  if (file.write(json) != json.size()) {
    if (error) *error = QString("cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

}  // namespace ui
