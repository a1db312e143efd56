// sightline-cli bench-pick DIR [--rays N] [--sample-distance MM] [--preset NAME] [--series UID] [--json]
//                            [--sample-distances VOXELS,... [--neighbourhood-sizes K,...]] (bench_sweep.h)
// Times one pick per method over reproducible random rays through the series, beside a
// touch-only loop that reads the same voxels without classifying or compositing.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <vector>

#include "cli/bench_sweep.h"
#include "cli/commands.h"
#include "cli/number_args.h"
#include "cli/volume_loading.h"
#include "picking/benchmark_rays.h"
#include "picking/pick.h"
#include "picking/ray_clip.h"
#include "picking/sampling.h"

namespace {

constexpr picking::Method kMethods[] = {picking::Method::Wysiwyp,  picking::Method::FirstHit,
                                        picking::Method::Threshold, picking::Method::Isovalue,
                                        picking::Method::MaxValue, picking::Method::MaxContribution};

// Median seconds of one call over the rays (each ray timed on its own after one warm-up pass).
double medianSeconds(const std::vector<picking::Ray>& rays, const std::function<double(const picking::Ray&)>& once) {
  volatile double sink = 0;
  for (std::size_t i = 0; i < std::min<std::size_t>(rays.size(), 32); ++i) sink = sink + once(rays[i]);
  std::vector<double> seconds;
  seconds.reserve(rays.size());
  for (const picking::Ray& ray : rays) {
    const auto t0 = std::chrono::steady_clock::now();
    sink = sink + once(ray);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
  return seconds[seconds.size() / 2];
}

QJsonObject timeAll(const picking::Picker& picker, const std::vector<picking::Ray>& rays) {
  QJsonObject methods;
  for (picking::Method m : kMethods) {
    picking::PickOptions o;
    o.method = m;
    const double t = medianSeconds(rays, [&](const picking::Ray& r) { return picker.pick(r, o).s; });
    methods[picking::methodName(m)] = QJsonObject{{"median_seconds", t}};
  }
  const picking::Scene& scene = picker.scene();
  const picking::IndexFrame frame = picking::indexFrame(scene.volume);
  const double touch = medianSeconds(rays, [&](const picking::Ray& r) {
    const auto seg = picking::clipRay(scene, frame, r);
    return seg ? picking::touchRay(scene, frame, *seg) : 0.0;
  });
  return QJsonObject{{"methods", methods}, {"touch_only", QJsonObject{{"median_seconds", touch}}}};
}

void printText(const char* title, const QJsonObject& o) {
  const double touch = o["touch_only"].toObject()["median_seconds"].toDouble();
  std::printf("%s rays (median per ray):\n  %-17s %8.2f us\n", title, "touch-only", touch * 1e6);
  const QJsonObject methods = o["methods"].toObject();
  for (picking::Method m : kMethods) {
    const double t = methods[picking::methodName(m)].toObject()["median_seconds"].toDouble();
    std::printf("  %-17s %8.2f us  (%.2fx touch-only)\n", picking::methodName(m), t * 1e6, t / touch);
  }
}

}  // namespace

int cli::runBenchPick(const Args& args) {
  std::string dir, seriesUid, presetName = "ct-bone";
  long rays = 2000;
  double sampleDistanceMm = 0;
  bool json = false;
  PickSweep sweep;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--rays") rays = parseCount(a, cli::flagValue(args, i));
    else if (a == "--sample-distance") sampleDistanceMm = parseNumber(a, cli::flagValue(args, i));
    else if (a == "--preset") presetName = cli::flagValue(args, i);
    else if (a == "--series") seriesUid = cli::flagValue(args, i);
    else if (a == "--json") json = true;
    else if (a == "--sample-distances") sweep.sampleDistancesVoxels = parseDistanceList(a, cli::flagValue(args, i));  // bench_sweep.h
    else if (a == "--neighbourhood-sizes") sweep.neighbourhoodSizes = parseNeighbourhoodList(a, cli::flagValue(args, i));
    else if (!a.empty() && a[0] == '-') throw std::runtime_error("unknown option '" + a + "' for bench-pick");
    else if (dir.empty()) dir = a;
    else throw std::runtime_error("unexpected argument '" + a + "' (one DIR only)");
  }
  if (dir.empty()) throw std::runtime_error("bench-pick needs a DIR");
  if (sampleDistanceMm != 0 && !(sampleDistanceMm >= 1e-3))
    throw std::runtime_error("--sample-distance must be at least 0.001 mm");
  if (rays > 1000000) throw std::runtime_error("--rays must be at most 1000000");

  picking::Scene scene;
  scene.tf = picking::preset(presetName);
  const auto volume = loadPickVolume(dir, seriesUid);
  scene.volume = volume->view();
  scene.sampleDistanceMm = sampleDistanceMm > 0 ? sampleDistanceMm : defaultSampleDistanceMm(*volume);
  if (sweep.requested()) {
    const QJsonObject s = runPickSweep(scene, sweep, static_cast<int>(std::min(rays, 200L)));
    if (json) std::printf("%s\n", QJsonDocument(s).toJson(QJsonDocument::Indented).constData());
    else printPickSweep(s);
    return 0;
  }
  const picking::Picker picker(scene);

  const int n = static_cast<int>(rays);
  QJsonObject out = timeAll(picker, picking::randomRaysThroughVolume(scene.volume, n, picking::RayDirections::Oblique));
  const QJsonObject axis =
      timeAll(picker, picking::randomRaysThroughVolume(scene.volume, n, picking::RayDirections::AxisAligned));
  out["axis_aligned"] = axis;
  out["rays"] = n;
  out["sample_distance_mm"] = scene.sampleDistanceMm;
  out["preset"] = QString::fromStdString(presetName);
  const auto& dims = scene.volume.grid.dims;
  out["dimensions"] = QJsonArray{double(dims[0]), double(dims[1]), double(dims[2])};
  if (json) {
    std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Indented).constData());
  } else {
    std::printf("%lld x %lld x %lld voxels, %d rays, sample distance %.3f mm, preset %s\n",
                static_cast<long long>(dims[0]), static_cast<long long>(dims[1]), static_cast<long long>(dims[2]), n,
                scene.sampleDistanceMm, presetName.c_str());
    printText("oblique", out);
    printText("axis-aligned", axis);
  }
  return 0;
}
