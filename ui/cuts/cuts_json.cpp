#include "ui/cuts/cuts_json.h"

#include <QJsonArray>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ui {
namespace {

[[noreturn]] void invalid(const std::string& what) { throw std::runtime_error("cuts: " + what); }

QJsonArray vec(const core::Vec3& v) { return {v.x, v.y, v.z}; }
double number(const QJsonValue& v, const char* what) {
  if (!v.isDouble() || !std::isfinite(v.toDouble())) invalid(std::string(what) + " must be a finite number");
  return v.toDouble();
}
core::Vec3 vec(const QJsonValue& v, const char* what) {
  const QJsonArray a = v.toArray();
  if (!v.isArray() || a.size() != 3) invalid(std::string(what) + " must be three numbers");
  return {number(a[0], what), number(a[1], what), number(a[2], what)};
}

}  // namespace

QJsonObject cutsJson(const CutsState& c) {
  QJsonObject o;
  o["frame_of_reference_uid"] = QString::fromStdString(c.frameOfReferenceUid);
  if (c.cropIndex) {
    QJsonArray box;
    for (double v : *c.cropIndex) box.append(v);
    o["crop_index"] = box;
  }
  if (c.clipPlane) o["clip_plane"] = QJsonObject{{"point", vec(c.clipPlane->pointLps)}, {"normal", vec(c.clipPlane->normal)}};
  if (c.markerLps) o["marker"] = vec(*c.markerLps);
  QJsonArray scissors;
  for (const picking::ScissorsCut& s : c.scissors) {
    QJsonArray polygon;
    for (const auto& p : s.polygonMm) polygon.append(QJsonArray{p[0], p[1]});
    QJsonObject so{{"origin", vec(s.originLps)}, {"u", vec(s.uAxis)}, {"v", vec(s.vAxis)},
                   {"polygon_mm", polygon}, {"cut", s.cutInside ? "inside" : "outside"}};
    if (s.eyeLps) so["eye"] = vec(*s.eyeLps);
    scissors.append(so);
  }
  o["scissors"] = scissors;
  QJsonArray surfaces;
  for (const SurfaceItem& s : c.surfaces)
    surfaces.append(QJsonObject{{"path", QString::fromStdString(s.path)},
                                {"name", QString::fromStdString(s.name)},
                                {"opacity", s.opacity},
                                {"colour", QJsonArray{s.colour[0], s.colour[1], s.colour[2]}},
                                {"visible", s.visible}});
  o["surfaces"] = surfaces;
  return o;
}

CutsState cutsFromJson(const QJsonObject& o) {
  CutsState c;
  c.frameOfReferenceUid = o.value("frame_of_reference_uid").toString().toStdString();
  if (o.contains("crop_index")) {
    const QJsonArray a = o.value("crop_index").toArray();
    if (a.size() != 6) invalid("'crop_index' must be six numbers");
    std::array<double, 6> box{};
    for (int i = 0; i < 6; ++i) box[size_t(i)] = number(a[i], "'crop_index'");
    for (int i = 0; i < 3; ++i)
      if (!(box[size_t(2 * i)] <= box[size_t(2 * i + 1)])) invalid("'crop_index' needs min <= max on each axis");
    c.cropIndex = box;
  }
  if (o.contains("clip_plane")) {
    const QJsonObject p = o.value("clip_plane").toObject();
    c.clipPlane = picking::ClipPlane{vec(p.value("point"), "the clip plane's point"), vec(p.value("normal"), "the clip plane's normal")};
    if (core::norm(c.clipPlane->normal) == 0) invalid("the clip plane's normal is zero");
  }
  if (o.contains("marker")) c.markerLps = vec(o.value("marker"), "'marker'");
  for (const QJsonValue& v : o.value("scissors").toArray()) {
    const QJsonObject so = v.toObject();
    picking::ScissorsCut s;
    s.originLps = vec(so.value("origin"), "a scissors origin");
    s.uAxis = vec(so.value("u"), "a scissors axis");
    s.vAxis = vec(so.value("v"), "a scissors axis");
    if (so.contains("eye")) s.eyeLps = vec(so.value("eye"), "a scissors eye");
    for (const QJsonValue& p : so.value("polygon_mm").toArray()) {
      const QJsonArray xy = p.toArray();
      if (xy.size() != 2) invalid("a scissors polygon point must be two numbers");
      s.polygonMm.push_back({number(xy[0], "a polygon point"), number(xy[1], "a polygon point")});
    }
    if (s.polygonMm.size() < 3) invalid("a scissors polygon needs at least 3 points");
    const QString cut = so.value("cut").toString();
    if (cut != "inside" && cut != "outside") invalid("a scissors 'cut' must be \"inside\" or \"outside\"");
    s.cutInside = cut == "inside";
    c.scissors.push_back(std::move(s));
  }
  for (const QJsonValue& v : o.value("surfaces").toArray()) {
    const QJsonObject so = v.toObject();
    SurfaceItem s;
    s.path = so.value("path").toString().toStdString();
    s.name = so.value("name").toString().toStdString();
    s.opacity = number(so.value("opacity"), "a surface's opacity");
    if (!(s.opacity >= 0 && s.opacity <= 1)) invalid("a surface's opacity must lie in [0, 1]");
    const QJsonArray rgb = so.value("colour").toArray();
    if (rgb.size() != 3) invalid("a surface's colour must be three numbers");
    for (int i = 0; i < 3; ++i) s.colour[size_t(i)] = number(rgb[i], "a surface's colour");
    s.visible = so.value("visible").toBool(true);
    if (s.path.empty()) invalid("a surface needs its file's path");
    c.surfaces.push_back(std::move(s));
  }
  return c;
}

}  // namespace ui
