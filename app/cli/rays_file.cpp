#include "cli/rays_file.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <stdexcept>

#include "markups/json_file.h"

namespace cli {
namespace {

constexpr qint64 kMaxFileBytes = 64 << 20;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("rays file " + path + ": " + what);
}

bool readVec3(const QJsonValue& v, picking::Vec3& out) {
  const QJsonArray a = v.toArray();
  if (!v.isArray() || a.size() != 3) return false;
  for (int c = 0; c < 3; ++c) {
    if (!a[c].isDouble() || !std::isfinite(a[c].toDouble())) return false;
    out[c] = a[c].toDouble();
  }
  return true;
}

}  // namespace

std::vector<picking::Ray> readRaysFile(const std::string& path) {
  QJsonDocument doc;
  try {
    doc = markups::readJsonFile(path, kMaxFileBytes,
                                [](qint64 bytes) { return "is too large (" + std::to_string(bytes) + " bytes)"; });
  } catch (const markups::JsonFileError& e) {
    fail(path, e.what());
  }
  if (!doc.isObject() || !doc.object().value("rays").isArray()) fail(path, "needs a \"rays\" array");
  const QJsonArray rays = doc.object().value("rays").toArray();
  if (rays.isEmpty()) fail(path, "holds no rays");
  std::vector<picking::Ray> out;
  for (int i = 0; i < rays.size(); ++i) {
    const QJsonObject r = rays[i].toObject();
    picking::Ray ray;
    if (!readVec3(r.value("origin"), ray.originLps) || !readVec3(r.value("direction"), ray.direction))
      fail(path, "ray " + std::to_string(i + 1) + " needs an origin and a direction of three finite numbers each");
    if (!(core::norm(ray.direction) > 0)) fail(path, "ray " + std::to_string(i + 1) + " has a zero direction");
    out.push_back(ray);
  }
  return out;
}

}  // namespace cli
