#include "ui/rendering/tf_file.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "markups/json_file.h"

namespace ui {
namespace {

// A transfer function is a few kB; anything far larger is not one (and must not be slurped).
constexpr qint64 kMaxFileBytes = 1 << 20;
const char* const kKeys[] = {"name",  "scalar_opacity",  "color", "gradient_opacity", "opacity_unit_distance",
                             "shade", "sample_distance"};

// The problem alone; the caller prefixes the file.
using Invalid = markups::JsonFileError;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("transfer function " + path + ": " + what);
}

// [[x, v1, ...], ...] with N numbers per point, x strictly increasing and every value after x
// within [0, 1].
template <std::size_t N>
std::vector<std::array<double, N>> points(const QJsonObject& o, const char* key) {
  const std::string k = std::string("'") + key + "'";
  std::vector<std::array<double, N>> out;
  const QJsonValue v = o.value(key);
  if (!v.isArray()) throw Invalid(k + " must be an array of points");
  for (const QJsonValue& pv : v.toArray()) {
    const QJsonArray p = pv.toArray();
    if (!pv.isArray() || p.size() != static_cast<int>(N))
      throw Invalid("every " + k + " point needs " + std::to_string(N) + " numbers");
    std::array<double, N> point{};
    for (std::size_t i = 0; i < N; ++i) {
      if (!p[static_cast<int>(i)].isDouble()) throw Invalid(k + " holds a non-number");
      point[i] = p[static_cast<int>(i)].toDouble();
      if (!std::isfinite(point[i])) throw Invalid(k + " holds a non-finite number");
      if (i > 0 && (point[i] < 0 || point[i] > 1)) throw Invalid(k + " values must lie in [0, 1]");
    }
    if (!out.empty() && !(point[0] > out.back()[0])) throw Invalid(k + " points must have increasing values");
    out.push_back(point);
  }
  if (out.empty()) throw Invalid(k + " is empty");
  return out;
}

double positiveNumber(const QJsonObject& o, const char* key) {
  const QJsonValue v = o.value(key);
  if (!v.isDouble() || !(v.toDouble() > 0) || !std::isfinite(v.toDouble()))
    throw Invalid(std::string("'") + key + "' must be a positive number (mm)");
  return v.toDouble();
}

picking::TransferFunction parse(const QJsonDocument& doc, const std::string& defaultName) {
  if (!doc.isObject()) throw Invalid("must hold a JSON object");
  const QJsonObject o = doc.object();
  for (auto it = o.begin(); it != o.end(); ++it)
    if (std::find(std::begin(kKeys), std::end(kKeys), it.key().toStdString()) == std::end(kKeys))
      throw Invalid("unknown key '" + it.key().toStdString() +
                    "' (known: name, scalar_opacity, color, gradient_opacity, opacity_unit_distance, "
                    "sample_distance, shade)");

  picking::TransferFunction tf;
  tf.name = defaultName;
  if (o.contains("name")) {
    if (!o.value("name").isString()) throw Invalid("'name' must be a string");
    tf.name = o.value("name").toString().toStdString();
  }
  tf.scalarOpacity.points = points<2>(o, "scalar_opacity");
  if (o.contains("color")) tf.color = points<4>(o, "color");
  if (o.contains("gradient_opacity")) tf.gradientOpacity.points = points<2>(o, "gradient_opacity");
  if (o.contains("opacity_unit_distance")) tf.opacityUnitDistanceMm = positiveNumber(o, "opacity_unit_distance");
  if (o.contains("sample_distance")) tf.sampleDistanceMm = positiveNumber(o, "sample_distance");
  if (o.contains("shade")) {
    if (!o.value("shade").isBool()) throw Invalid("'shade' must be true or false");
    tf.shade = o.value("shade").toBool();
  }
  return tf;
}

// Shortest text that reads back as the same double (NaN and infinities give text the reader
// refuses, so they cannot be written).
QByteArray number(double v) { return QByteArray::number(v, 'g', QLocale::FloatingPointShortest); }

template <std::size_t N>
QByteArray pointsText(const std::vector<std::array<double, N>>& pts) {
  QByteArray out = "[";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    out += i ? ",\n    [" : "\n    [";
    for (std::size_t c = 0; c < N; ++c) out += (c ? ", " : "") + number(pts[i][c]);
    out += "]";
  }
  return out + "]";
}

// One point per line so that a person can read and edit the file.
QByteArray toJson(const picking::TransferFunction& tf) {
  // A one-element array is the simplest way to have Qt quote and escape the name.
  QByteArray name = QJsonDocument(QJsonArray{QString::fromStdString(tf.name)}).toJson(QJsonDocument::Compact);
  name = name.mid(1, name.size() - 2);
  QByteArray out = "{\n  \"name\": " + name;
  out += ",\n  \"scalar_opacity\": " + pointsText(tf.scalarOpacity.points);
  if (!tf.color.empty()) out += ",\n  \"color\": " + pointsText(tf.color);
  if (!tf.gradientOpacity.points.empty()) out += ",\n  \"gradient_opacity\": " + pointsText(tf.gradientOpacity.points);
  out += ",\n  \"opacity_unit_distance\": " + number(tf.opacityUnitDistanceMm);
  if (tf.sampleDistanceMm != 0) out += ",\n  \"sample_distance\": " + number(tf.sampleDistanceMm);
  out += QByteArray(",\n  \"shade\": ") + (tf.shade ? "true" : "false");
  return out + "\n}\n";
}

}  // namespace

picking::TransferFunction readTransferFunctionFile(const std::string& path) {
  try {
    return parse(markups::readJsonFile(path, kMaxFileBytes,
                                       [](qint64 bytes) {
                                         return "is too large for a transfer function (" + std::to_string(bytes) +
                                                " bytes)";
                                       }),
                 path);
  } catch (const Invalid& e) {
    fail(path, e.what());
  }
}

void writeTransferFunctionFile(const std::string& path, const picking::TransferFunction& tf) {
  const QByteArray json = toJson(tf);
  // Read it back before writing: what the reader refuses, or would read differently, is
  // never written.
  try {
    if (!sameTransferFunction(parse(markups::parseJson(json), tf.name), tf))
      fail(path, "not written: it would not read back the same");
  } catch (const Invalid& e) {
    fail(path, std::string("not written: ") + e.what());
  }
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit())
    fail(path, "cannot be written: " + file.errorString().toStdString());
}

QJsonObject transferFunctionJson(const picking::TransferFunction& tf) {
  return QJsonDocument::fromJson(toJson(tf)).object();
}

picking::TransferFunction transferFunctionFromJson(const QJsonObject& object) {
  try {
    return parse(QJsonDocument(object), "");
  } catch (const Invalid& e) {
    throw std::runtime_error(std::string("transfer function: ") + e.what());
  }
}

bool sameTransferFunction(const picking::TransferFunction& a, const picking::TransferFunction& b) {
  return a.name == b.name && a.scalarOpacity.points == b.scalarOpacity.points && a.color == b.color &&
         a.gradientOpacity.points == b.gradientOpacity.points && a.opacityUnitDistanceMm == b.opacityUnitDistanceMm &&
         a.shade == b.shade && a.sampleDistanceMm == b.sampleDistanceMm;
}

}  // namespace ui
