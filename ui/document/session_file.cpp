#include "ui/document/session_file.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <cmath>

#include "markups/json_file.h"
#include "ui/cuts/cuts_json.h"
#include "ui/rendering/tf_file.h"
#include "ui/segment/segment_json.h"

namespace ui {
namespace {

constexpr int kVersion = 1;
constexpr const char* kFormat = "sightline-session";
constexpr qint64 kMaxFileBytes = 64 << 20;

[[noreturn]] void invalid(const std::string& what) { throw SessionError(what); }

// ---- writing ----------------------------------------------------------------------------

QJsonValue text(const std::string& s) { return QString::fromStdString(s); }
QJsonArray vec(const core::Vec3& v) { return {v.x, v.y, v.z}; }
QJsonArray vecs(const picking::Polyline& points) {
  QJsonArray out;
  for (const core::Vec3& p : points) out.append(vec(p));
  return out;
}
template <size_t N>
QJsonArray vecs(const std::array<core::Vec3, N>& points) {
  return vecs(picking::Polyline(points.begin(), points.end()));
}

QJsonObject identityJson(const io::StudyIdentity& id) {
  return {{"patient_name", text(id.patientName)},       {"patient_id", text(id.patientId)},
          {"patient_birth_date", text(id.patientBirthDate)}, {"patient_sex", text(id.patientSex)},
          {"patient_age", text(id.patientAge)},         {"study_uid", text(id.studyUid)},
          {"study_date", text(id.studyDate)},           {"study_time", text(id.studyTime)},
          {"study_description", text(id.studyDescription)}, {"accession_number", text(id.accessionNumber)},
          {"institution", text(id.institution)},        {"series_number", text(id.seriesNumber)},
          {"series_date", text(id.seriesDate)},         {"series_time", text(id.seriesTime)},
          {"frame_of_reference_uid", text(id.frameOfReferenceUid)}};
}

const char* slabModeName(render::SlabMode m) {
  return m == render::SlabMode::Mip ? "mip" : (m == render::SlabMode::MinIp ? "minip" : "mean");
}

QJsonObject documentJson(const DocumentState& d) {
  QJsonArray picks;
  for (size_t i = 0; i < d.picks.size(); ++i) {
    const markups::Point& p = d.picks[i];
    const PickHow how = i < d.picksHow.size() ? d.picksHow[i] : PickHow{"imported", "file"};
    picks.append(QJsonObject{{"label", text(p.label)},
                             {"position", vec(p.positionLps)},
                             {"description", text(p.description)},
                             {"frame_of_reference_uid", text(p.frameOfReferenceUid)},
                             {"method", text(how.method)},
                             {"position_rule", text(how.position)}});
  }
  QJsonArray lines, angles, curves;
  for (const markups::Line& l : d.lines)
    lines.append(QJsonObject{{"name", text(l.name)}, {"points", vecs(l.pointsLps)}, {"frame_of_reference_uid", text(l.frameOfReferenceUid)}});
  for (const markups::Angle& a : d.angles)
    angles.append(QJsonObject{{"name", text(a.name)}, {"points", vecs(a.pointsLps)}, {"frame_of_reference_uid", text(a.frameOfReferenceUid)}});
  for (const markups::Curve& c : d.otherCurves)
    curves.append(QJsonObject{{"name", text(c.name)}, {"points", vecs(c.pointsLps)}, {"frame_of_reference_uid", text(c.frameOfReferenceUid)}});
  QJsonObject o{{"picks", picks},
                {"lines", lines},
                {"angles", angles},
                {"curve", QJsonObject{{"points", vecs(d.curve)}, {"frame_of_reference_uid", text(d.curveFrameOfReference)}}},
                {"other_curves", curves}};
  if (d.rendering)
    o["rendering"] = QJsonObject{{"transfer_function", transferFunctionJson(d.rendering->tf)},
                                 {"gradient_opacity", d.rendering->gradientOpacity},
                                 {"sample_distance_mm", d.rendering->sampleDistanceMm},
                                 {"blend", d.rendering->blend == picking::BlendMode::MaximumIntensity ? "mip" : "composite"}};
  QJsonArray slabs;
  for (const render::Slab& s : d.slabs) slabs.append(QJsonObject{{"thickness_mm", s.thicknessMm}, {"mode", slabModeName(s.mode)}});
  o["slabs"] = slabs;
  QJsonArray normals, ups;
  for (int p = 0; p < 3; ++p) {
    normals.append(vec(d.oblique.normal(static_cast<render::MprPane>(p))));
    ups.append(vec(d.oblique.up(static_cast<render::MprPane>(p))));
  }
  o["oblique"] = QJsonObject{{"normals", normals}, {"ups", ups}};
  if (!d.segments.empty()) o["segments"] = segmentsJson(d.segments);  // ui/segment/segment_json.h
  o["cuts"] = cutsJson(d.cuts);  // ui/cuts/cuts_json.h
  return o;
}

QJsonObject viewsJson(const SessionViews& v) {
  QJsonObject o{{"window", v.window},
                {"level", v.level},
                {"crosshair", vec(v.crosshairLps)},
                {"camera", QJsonObject{{"position", vec(v.camera.position)},
                                       {"focal_point", vec(v.camera.focalPoint)},
                                       {"view_up", vec(v.camera.viewUp)},
                                       {"view_angle_deg", v.camera.viewAngleDeg}}},
                {"volume_shown", v.volumeShown},
                {"layout", v.pickedPlaneLayout ? "picked-plane" : "grid"},
                {"maximised_pane", v.maximisedPane},
                {"hide_patient_details", v.hidePatientDetails}};
  if (v.slice)
    o["slice"] = QJsonObject{{"centre", vec(v.slice->centreLps)}, {"normal", vec(v.slice->normalLps)},
                             {"right", vec(v.slice->rightLps)},   {"up", vec(v.slice->upLps)},
                             {"pixel_mm", v.slice->pixelMm},      {"width", v.slice->width},
                             {"height", v.slice->height}};
  return o;
}

// ---- reading ----------------------------------------------------------------------------

QJsonObject object(const QJsonObject& o, const char* key, bool required = true) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined() && !required) return {};
  if (!v.isObject()) invalid(std::string("'") + key + "' must be an object");
  return v.toObject();
}
QJsonArray array(const QJsonObject& o, const char* key) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined()) return {};
  if (!v.isArray()) invalid(std::string("'") + key + "' must be an array");
  return v.toArray();
}
std::string string(const QJsonObject& o, const char* key) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined()) return {};
  if (!v.isString()) invalid(std::string("'") + key + "' must be a string");
  return v.toString().toStdString();
}
double number(const QJsonObject& o, const char* key, double fallback) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined()) return fallback;
  if (!v.isDouble() || !std::isfinite(v.toDouble())) invalid(std::string("'") + key + "' must be a finite number");
  return v.toDouble();
}
bool boolean(const QJsonObject& o, const char* key, bool fallback) {
  const QJsonValue v = o.value(key);
  if (v.isUndefined()) return fallback;
  if (!v.isBool()) invalid(std::string("'") + key + "' must be true or false");
  return v.toBool();
}
core::Vec3 vec(const QJsonValue& v, const char* what) {
  const QJsonArray a = v.toArray();
  if (!v.isArray() || a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble())
    invalid(std::string(what) + " must be three numbers");
  const core::Vec3 p{a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) invalid(std::string(what) + " is not finite");
  return p;
}
core::Vec3 vec(const QJsonObject& o, const char* key) { return vec(o.value(key), key); }
picking::Polyline points(const QJsonObject& o, const char* what) {
  picking::Polyline out;
  for (const QJsonValue& v : array(o, "points")) out.push_back(vec(v, what));
  return out;
}
template <size_t N>
std::array<core::Vec3, N> fixedPoints(const QJsonObject& o, const char* what) {
  const picking::Polyline p = points(o, what);
  if (p.size() != N) invalid(std::string(what) + " needs " + std::to_string(N) + " points");
  std::array<core::Vec3, N> out;
  std::copy(p.begin(), p.end(), out.begin());
  return out;
}

io::StudyIdentity parseIdentity(const QJsonObject& o) {
  io::StudyIdentity id;
  id.patientName = string(o, "patient_name");
  id.patientId = string(o, "patient_id");
  id.patientBirthDate = string(o, "patient_birth_date");
  id.patientSex = string(o, "patient_sex");
  id.patientAge = string(o, "patient_age");
  id.studyUid = string(o, "study_uid");
  id.studyDate = string(o, "study_date");
  id.studyTime = string(o, "study_time");
  id.studyDescription = string(o, "study_description");
  id.accessionNumber = string(o, "accession_number");
  id.institution = string(o, "institution");
  id.seriesNumber = string(o, "series_number");
  id.seriesDate = string(o, "series_date");
  id.seriesTime = string(o, "series_time");
  id.frameOfReferenceUid = string(o, "frame_of_reference_uid");
  return id;
}

DocumentState parseDocument(const QJsonObject& o) {
  DocumentState d;
  for (const QJsonValue& v : array(o, "picks")) {
    const QJsonObject p = v.toObject();
    d.picks.push_back({string(p, "label"), vec(p, "position"), string(p, "description"), string(p, "frame_of_reference_uid")});
    d.picksHow.push_back({string(p, "method"), string(p, "position_rule")});
  }
  for (const QJsonValue& v : array(o, "lines")) {
    const QJsonObject l = v.toObject();
    d.lines.push_back({string(l, "name"), fixedPoints<2>(l, "a line"), string(l, "frame_of_reference_uid")});
  }
  for (const QJsonValue& v : array(o, "angles")) {
    const QJsonObject a = v.toObject();
    d.angles.push_back({string(a, "name"), fixedPoints<3>(a, "an angle"), string(a, "frame_of_reference_uid")});
  }
  const QJsonObject curve = object(o, "curve", false);
  d.curve = points(curve, "the curve");
  if (d.curve.size() == 1) invalid("the curve needs at least two points");
  d.curveFrameOfReference = string(curve, "frame_of_reference_uid");
  for (const QJsonValue& v : array(o, "other_curves")) {
    const QJsonObject c = v.toObject();
    markups::Curve curveOut{string(c, "name"), points(c, "a curve"), string(c, "frame_of_reference_uid")};
    if (curveOut.pointsLps.size() < 2) invalid("a curve needs at least two points");
    d.otherCurves.push_back(curveOut);
  }
  if (o.contains("rendering")) {
    const QJsonObject r = object(o, "rendering");
    RenderingChoice choice;
    try {
      choice.tf = transferFunctionFromJson(object(r, "transfer_function"));
    } catch (const std::runtime_error& e) {
      invalid(e.what());
    }
    choice.gradientOpacity = boolean(r, "gradient_opacity", false);
    choice.sampleDistanceMm = number(r, "sample_distance_mm", 0);
    if (!(choice.sampleDistanceMm > 0)) invalid("'sample_distance_mm' must be positive");
    const std::string blend = string(r, "blend");
    if (blend != "composite" && blend != "mip") invalid("'blend' must be composite or mip");
    choice.blend = blend == "mip" ? picking::BlendMode::MaximumIntensity : picking::BlendMode::Composite;
    d.rendering = choice;
  }
  const QJsonArray slabs = array(o, "slabs");
  if (!slabs.isEmpty() && slabs.size() != int(d.slabs.size())) invalid("'slabs' must hold one slab per pane (4)");
  for (int i = 0; i < slabs.size(); ++i) {
    const QJsonObject s = slabs[i].toObject();
    const double t = number(s, "thickness_mm", 0);
    if (t < 0) invalid("a slab's thickness must not be negative");
    const std::string mode = string(s, "mode");
    if (mode != "mip" && mode != "minip" && mode != "mean") invalid("a slab's mode must be mip, minip or mean");
    d.slabs[size_t(i)] = {t, mode == "mip" ? render::SlabMode::Mip
                                           : (mode == "minip" ? render::SlabMode::MinIp : render::SlabMode::Mean)};
  }
  if (o.contains("oblique")) {
    const QJsonObject ob = object(o, "oblique");
    const QJsonArray n = array(ob, "normals"), u = array(ob, "ups");
    if (n.size() != 3 || u.size() != 3) invalid("'oblique' needs three normals and three ups");
    std::array<core::Vec3, 3> normals, ups;
    for (int p = 0; p < 3; ++p) {
      normals[size_t(p)] = vec(n[p], "an oblique normal");
      ups[size_t(p)] = vec(u[p], "an oblique up");
    }
    try {
      d.oblique = render::ObliqueFrame(normals, ups);
    } catch (const std::invalid_argument& e) {
      invalid(e.what());
    }
  }
  try {
    d.segments = segmentsFromJson(array(o, "segments"));
  } catch (const std::runtime_error& e) {
    invalid(e.what());
  }
  if (o.contains("cuts")) {
    try {
      d.cuts = cutsFromJson(object(o, "cuts"));
    } catch (const std::runtime_error& e) {
      invalid(e.what());
    }
  }
  return d;
}

SessionViews parseViews(const QJsonObject& o) {
  SessionViews v;
  v.window = number(o, "window", v.window);
  v.level = number(o, "level", v.level);
  if (o.contains("crosshair")) v.crosshairLps = vec(o, "crosshair");
  if (o.contains("camera")) {
    const QJsonObject c = object(o, "camera");
    v.camera = {vec(c, "position"), vec(c, "focal_point"), vec(c, "view_up"), number(c, "view_angle_deg", 30)};
  }
  if (o.contains("slice")) {
    const QJsonObject s = object(o, "slice");
    render::SlicePlane plane;
    plane.centreLps = vec(s, "centre");
    plane.normalLps = vec(s, "normal");
    plane.rightLps = vec(s, "right");
    plane.upLps = vec(s, "up");
    plane.pixelMm = number(s, "pixel_mm", 1);
    plane.width = int(number(s, "width", 256));
    plane.height = int(number(s, "height", 256));
    if (!(plane.pixelMm > 0) || plane.width < 1 || plane.height < 1 || plane.width > 8192 || plane.height > 8192)
      invalid("the 3D view's slice has no sensible size");
    v.slice = plane;
  }
  v.volumeShown = boolean(o, "volume_shown", true);
  const std::string layout = string(o, "layout");
  if (!layout.empty() && layout != "grid" && layout != "picked-plane") invalid("'layout' must be grid or picked-plane");
  v.pickedPlaneLayout = layout == "picked-plane";
  v.maximisedPane = int(number(o, "maximised_pane", -1));
  if (v.maximisedPane < -1 || v.maximisedPane > 3) invalid("'maximised_pane' must be -1 to 3");
  v.hidePatientDetails = boolean(o, "hide_patient_details", false);
  return v;
}

}  // namespace

QByteArray sessionJson(const Session& s) {
  QJsonObject source{{"kind", text(s.source.kind)}, {"path", text(s.source.path)}};
  if (!s.source.server.empty()) source["server"] = text(s.source.server);
  const QJsonObject root{{"format", kFormat},
                         {"version", kVersion},
                         {"series", QJsonObject{{"series_uid", text(s.seriesUid)},
                                                {"identity", identityJson(s.identity)},
                                                {"source", source}}},
                         {"document", documentJson(s.document)},
                         {"views", viewsJson(s.views)}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Session parseSession(const QByteArray& json) {
  QJsonDocument doc;
  try {
    doc = markups::parseJson(json);
  } catch (const markups::JsonFileError& e) {
    invalid(e.what());
  }
  return parseSessionDocument(doc);
}

Session parseSessionDocument(const QJsonDocument& doc) {
  if (!doc.isObject() || doc.object().value("format").toString() != kFormat) invalid("not a Sightline session");
  const QJsonObject root = doc.object();
  const int version = int(number(root, "version", 0));
  if (version < 1) invalid("no session version");
  if (version > kVersion) invalid("written by a newer Sightline (session version " + std::to_string(version) + ")");
  Session s;
  const QJsonObject series = object(root, "series");
  s.seriesUid = string(series, "series_uid");
  s.identity = parseIdentity(object(series, "identity"));
  const QJsonObject source = object(series, "source");
  s.source = {string(source, "kind"), string(source, "path"), string(source, "server")};
  if (s.source.kind != "folder" && s.source.kind != "demo" && s.source.kind != "pacs")
    invalid("unknown series source '" + s.source.kind + "' (folder, demo or pacs)");
  if (s.source.kind != "demo" && s.source.path.empty()) invalid("the series source names no folder");
  s.document = parseDocument(object(root, "document"));
  s.views = parseViews(object(root, "views", false));
  return s;
}

void writeSessionFile(const std::string& path, const Session& session) {
  const QByteArray json = sessionJson(session);
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit())
    throw SessionError("session " + path + ": cannot be written: " + file.errorString().toStdString());
}

Session readSessionFile(const std::string& path) {
  try {
    return parseSessionDocument(markups::readJsonFile(path, kMaxFileBytes, [](qint64 bytes) {
      return "is too large for a session (" + std::to_string(bytes) + " bytes)";
    }));
  } catch (const markups::JsonFileError& e) {
    throw SessionError("session " + path + ": " + e.what());
  } catch (const SessionError& e) {
    throw SessionError("session " + path + ": " + e.what());
  }
}

}  // namespace ui
