#include "ui/segment/segment_json.h"

#include <QByteArray>
#include <QJsonObject>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ui {
namespace {

QJsonArray triple(const core::Vec3& v) { return {v.x, v.y, v.z}; }

[[noreturn]] void bad(const std::string& what) { throw std::runtime_error("a segment's " + what); }

double finite(const QJsonValue& v, const char* what) {
  if (!v.isDouble() || !std::isfinite(v.toDouble())) bad(std::string(what) + " must be finite numbers");
  return v.toDouble();
}

std::vector<double> numbers(const QJsonObject& o, const char* key, int n) {
  const QJsonArray a = o.value(key).toArray();
  if (a.size() != n) bad(std::string("'") + key + "' must hold " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const QJsonValue& v : a) out.push_back(finite(v, key));
  return out;
}

}  // namespace

QJsonArray segmentsJson(const std::vector<Segment>& segments) {
  QJsonArray out;
  for (const Segment& s : segments) {
    const SegmentMask& m = *s.mask;
    QJsonArray direction;
    for (double d : m.grid.direction) direction.append(d);
    const std::vector<uint8_t> runs = runLengthEncode(m.inside);
    out.append(QJsonObject{
        {"id", s.id},
        {"name", QString::fromStdString(s.name)},
        {"colour", QJsonArray{s.colour[0], s.colour[1], s.colour[2]}},
        {"opacity", s.opacity},
        {"visible", s.visible},
        {"frame_of_reference_uid", QString::fromStdString(s.frameOfReferenceUid)},
        {"grid", QJsonObject{{"dims", QJsonArray{double(m.grid.dims[0]), double(m.grid.dims[1]), double(m.grid.dims[2])}},
                             {"spacing_mm", triple(m.grid.spacingMm)},
                             {"origin_lps", triple(m.grid.originLps)},
                             {"direction", direction}}},
        {"box_lo", QJsonArray{double(m.box.lo[0]), double(m.box.lo[1]), double(m.box.lo[2])}},
        {"box_hi", QJsonArray{double(m.box.hi[0]), double(m.box.hi[1]), double(m.box.hi[2])}},
        {"runs_base64", QString::fromLatin1(QByteArray(reinterpret_cast<const char*>(runs.data()), int(runs.size())).toBase64())}});
  }
  return out;
}

std::vector<Segment> segmentsFromJson(const QJsonArray& json) {
  std::vector<Segment> out;
  for (const QJsonValue& v : json) {
    if (!v.isObject()) bad("entry must be an object");
    const QJsonObject o = v.toObject();
    Segment s;
    s.id = int(finite(o.value("id"), "id"));
    s.name = o.value("name").toString().toStdString();
    const std::vector<double> c = numbers(o, "colour", 3);
    for (int i = 0; i < 3; ++i) {
      if (c[size_t(i)] < 0 || c[size_t(i)] > 255) bad("colour must be 0..255");
      s.colour[size_t(i)] = uint8_t(c[size_t(i)]);
    }
    // Sessions written before segments had a look hold neither: opaque and shown.
    if (o.contains("opacity")) {
      s.opacity = finite(o.value("opacity"), "opacity");
      if (s.opacity < 0 || s.opacity > 1) bad("opacity must be 0..1");
    }
    if (o.contains("visible")) {
      if (!o.value("visible").isBool()) bad("'visible' must be true or false");
      s.visible = o.value("visible").toBool();
    }
    s.frameOfReferenceUid = o.value("frame_of_reference_uid").toString().toStdString();
    auto mask = std::make_shared<SegmentMask>();
    const QJsonObject g = o.value("grid").toObject();
    const std::vector<double> dims = numbers(g, "dims", 3), sp = numbers(g, "spacing_mm", 3),
                              origin = numbers(g, "origin_lps", 3), dir = numbers(g, "direction", 9);
    for (int a = 0; a < 3; ++a) {
      if (dims[size_t(a)] < 1 || dims[size_t(a)] > 65536 || dims[size_t(a)] != std::floor(dims[size_t(a)]))
        bad("grid size is not sensible");
      if (!(sp[size_t(a)] > 0)) bad("spacing must be positive");
      mask->grid.dims[size_t(a)] = int64_t(dims[size_t(a)]);
    }
    mask->grid.spacingMm = {sp[0], sp[1], sp[2]};
    mask->grid.originLps = {origin[0], origin[1], origin[2]};
    for (size_t i = 0; i < 9; ++i) mask->grid.direction[i] = dir[i];
    const std::vector<double> lo = numbers(o, "box_lo", 3), hi = numbers(o, "box_hi", 3);
    for (size_t a = 0; a < 3; ++a) {
      if (lo[a] < 0 || hi[a] > dims[a] || lo[a] > hi[a] || lo[a] != std::floor(lo[a]) || hi[a] != std::floor(hi[a]))
        bad("box is not inside its grid");
      mask->box.lo[a] = int64_t(lo[a]);
      mask->box.hi[a] = int64_t(hi[a]);
    }
    const std::array<int64_t, 3> size = mask->size();
    const size_t voxels = mask->box.empty() ? 0 : size_t(size[0] * size[1] * size[2]);
    if (mask->box.empty()) mask->box = {};
    const QByteArray code = QByteArray::fromBase64(o.value("runs_base64").toString().toLatin1());
    mask->inside = runLengthDecode(std::vector<uint8_t>(code.begin(), code.end()), voxels);
    s.mask = std::move(mask);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace ui
