#include "cli/bench_sweep.h"

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "cli/number_args.h"
#include "picking/benchmark_rays.h"
#include "picking/pick.h"

namespace cli {
namespace {

constexpr double kReferenceVoxels = 1.0 / 32;
constexpr int kViewportPx = 64;  // the parallel camera around each ray; 1 pixel = 1 voxel

std::vector<std::string> splitCommas(const std::string& word) {
  std::vector<std::string> parts;
  std::stringstream in(word);
  for (std::string p; std::getline(in, p, ',');) parts.push_back(p);
  return parts;
}

double minSpacingMm(const picking::VolumeView& v) { return std::min({v.grid.spacingMm.x, v.grid.spacingMm.y, v.grid.spacingMm.z}); }

// A parallel camera whose central pixel's ray is `ray`, pixels one voxel apart.
picking::Camera cameraAlong(const picking::Ray& ray, double pixelMm) {
  picking::Camera c;
  c.positionLps = ray.originLps;
  c.focalPointLps = ray.originLps + ray.direction;
  const core::Vec3 d = core::normalized(ray.direction);
  c.viewUp = std::abs(d.z) < 0.9 ? core::Vec3{0, 0, 1} : core::Vec3{0, 1, 0};
  c.parallel = true;
  c.parallelScaleMm = 0.5 * kViewportPx * pixelMm;
  return c;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

}  // namespace

std::vector<double> parseDistanceList(const std::string& flag, const std::string& word) {
  std::vector<double> out;
  for (const std::string& p : splitCommas(word)) {
    const double v = parseNumber(flag, p);
    if (!(v >= 1.0 / 64 && v <= 16)) throw std::runtime_error(flag + " values must lie in 1/64..16 voxels, got '" + p + "'");
    out.push_back(v);
  }
  if (out.empty()) throw std::runtime_error(flag + " needs a comma-separated list");
  return out;
}

std::vector<int> parseNeighbourhoodList(const std::string& flag, const std::string& word) {
  std::vector<int> out;
  for (const std::string& p : splitCommas(word)) {
    const long k = parseCount(flag, p);
    if (k > 9 || k % 2 == 0) throw std::runtime_error(flag + " values must be odd, 1..9, got '" + p + "'");
    out.push_back(static_cast<int>(k));
  }
  if (out.empty()) throw std::runtime_error(flag + " needs a comma-separated list");
  return out;
}

QJsonObject runPickSweep(const picking::Scene& scene, const PickSweep& sweep, int rays) {
  const double voxelMm = minSpacingMm(scene.volume);
  const std::vector<picking::Ray> rayList =
      picking::randomRaysThroughVolume(scene.volume, rays, picking::RayDirections::Oblique);
  picking::Scene fine = scene;
  fine.sampleDistanceMm = kReferenceVoxels * voxelMm;
  const picking::Picker reference(fine);
  std::vector<picking::PickResult> truth;
  for (const picking::Ray& r : rayList) truth.push_back(reference.pick(r));

  QJsonArray settings;
  for (double f : sweep.sampleDistancesVoxels) {
    picking::Scene s = scene;
    s.sampleDistanceMm = f * voxelMm;
    const picking::Picker picker(s);
    for (int k : sweep.neighbourhoodSizes) {
      picking::PickOptions o;
      o.neighbourhoodSize = k;
      std::vector<double> seconds, deviation;
      int agree = 0;
      for (std::size_t i = 0; i < rayList.size(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const picking::PickResult p = pickAtPixel(picker, cameraAlong(rayList[i], voxelMm), kViewportPx, kViewportPx,
                                                  0.5 * kViewportPx, 0.5 * kViewportPx, o);
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (p.hit != truth[i].hit) continue;
        ++agree;
        if (p.hit) deviation.push_back(core::norm(p.positionLps - truth[i].positionLps));
      }
      settings.append(QJsonObject{{"sample_distance_voxels", f},
                                  {"sample_distance_mm", s.sampleDistanceMm},
                                  {"neighbourhood_size", k},
                                  {"median_seconds", quantile(seconds, 0.5)},
                                  {"median_deviation_mm", quantile(deviation, 0.5)},
                                  {"p90_deviation_mm", quantile(deviation, 0.9)},
                                  {"hit_agreement", double(agree) / rayList.size()}});
    }
  }
  return QJsonObject{{"rays", rays},
                     {"voxel_mm", voxelMm},
                     {"reference_sample_distance_voxels", kReferenceVoxels},
                     {"method", "wysiwyp centre"},
                     {"settings", settings}};
}

void printPickSweep(const QJsonObject& sweep) {
  std::printf("WYSIWYP cost of accuracy, %d oblique rays, reference %.4f voxel (1 voxel = %.3f mm)\n",
              sweep["rays"].toInt(), sweep["reference_sample_distance_voxels"].toDouble(),
              sweep["voxel_mm"].toDouble());
  std::printf("  %8s %6s %12s %14s %11s %10s\n", "voxels", "k", "median us", "median dev mm", "p90 dev mm", "hit agree");
  for (const auto& v : sweep["settings"].toArray()) {
    const QJsonObject s = v.toObject();
    std::printf("  %8.3f %6d %12.2f %14.3f %11.3f %10.3f\n", s["sample_distance_voxels"].toDouble(),
                s["neighbourhood_size"].toInt(), s["median_seconds"].toDouble() * 1e6,
                s["median_deviation_mm"].toDouble(), s["p90_deviation_mm"].toDouble(),
                s["hit_agreement"].toDouble());
  }
}

}  // namespace cli
