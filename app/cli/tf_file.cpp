#include "cli/tf_file.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <stdexcept>

namespace cli {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("transfer function " + path + ": " + what);
}

// [[x, v1, ...], ...] with `width` numbers per point, x strictly increasing and every value
// after x within [0, 1].
template <std::size_t N>
std::vector<std::array<double, N>> points(const std::string& path, const QJsonObject& o, const char* key) {
  std::vector<std::array<double, N>> out;
  const QJsonValue v = o.value(key);
  if (!v.isArray()) fail(path, std::string("'") + key + "' must be an array of points");
  for (const QJsonValue& pv : v.toArray()) {
    const QJsonArray p = pv.toArray();
    if (!pv.isArray() || p.size() != static_cast<int>(N))
      fail(path, std::string("every '") + key + "' point needs " + std::to_string(N) + " numbers");
    std::array<double, N> point{};
    for (std::size_t i = 0; i < N; ++i) {
      if (!p[static_cast<int>(i)].isDouble()) fail(path, std::string("'") + key + "' holds a non-number");
      point[i] = p[static_cast<int>(i)].toDouble();
      if (!std::isfinite(point[i])) fail(path, std::string("'") + key + "' holds a non-finite number");
      if (i > 0 && (point[i] < 0 || point[i] > 1)) fail(path, std::string("'") + key + "' values must lie in [0, 1]");
    }
    if (!out.empty() && !(point[0] > out.back()[0]))
      fail(path, std::string("'") + key + "' points must have increasing values");
    out.push_back(point);
  }
  if (out.empty()) fail(path, std::string("'") + key + "' is empty");
  return out;
}

double positiveNumber(const std::string& path, const QJsonObject& o, const char* key) {
  const QJsonValue v = o.value(key);
  if (!v.isDouble() || !(v.toDouble() > 0) || !std::isfinite(v.toDouble()))
    fail(path, std::string("'") + key + "' must be a positive number (mm)");
  return v.toDouble();
}

}  // namespace

picking::TransferFunction readTransferFunctionFile(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly)) fail(path, "cannot be read");
  QJsonParseError err{};
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &err);
  if (doc.isNull()) fail(path, "invalid JSON: " + err.errorString().toStdString());
  if (!doc.isObject()) fail(path, "must hold a JSON object");
  const QJsonObject o = doc.object();

  picking::TransferFunction tf;
  tf.name = o.value("name").toString(QString::fromStdString(path)).toStdString();
  tf.scalarOpacity.points = points<2>(path, o, "scalar_opacity");
  if (o.contains("color")) tf.color = points<4>(path, o, "color");
  if (o.contains("gradient_opacity")) tf.gradientOpacity.points = points<2>(path, o, "gradient_opacity");
  if (o.contains("opacity_unit_distance")) tf.opacityUnitDistanceMm = positiveNumber(path, o, "opacity_unit_distance");
  if (o.contains("sample_distance")) tf.sampleDistanceMm = positiveNumber(path, o, "sample_distance");
  if (o.contains("shade")) {
    if (!o.value("shade").isBool()) fail(path, "'shade' must be true or false");
    tf.shade = o.value("shade").toBool();
  }
  return tf;
}

}  // namespace cli
