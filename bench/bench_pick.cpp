// Picking benchmark: time per pick for every method over random rays through a 512^3
// int16 CT-like volume (0.5 mm voxels, sample distance 0.5 mm, ct-bone), beside a
// touch-only loop that reads the same voxels without classifying or compositing.
//   bench_pick [--volume-size=N] [--smoke] [Google Benchmark flags]   (bench/gbench_main.h)
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench/gbench_main.h"
#include "picking/benchmark_rays.h"
#include "picking/pick.h"
#include "picking/ray_clip.h"
#include "picking/sampling.h"

namespace {

struct Fixture {
  int size = 512;
  std::vector<int16_t> voxels;
  picking::Scene scene;
  std::unique_ptr<picking::Picker> picker;
  picking::IndexFrame frame;
  std::vector<picking::Ray> rays[2];  // AxisAligned, Oblique
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// Air outside an elliptic body of soft tissue (40 HU) holding bone spheres, with noise.
void build(Fixture& f) {
  const int n = f.size;
  const double spacing = 256.0 / n;
  f.voxels.resize(std::size_t(n) * n * n);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 15);
  struct Ball { double x, y, z, r2; };
  std::vector<Ball> balls;
  std::uniform_real_distribution<double> u(-60, 60);
  for (int i = 0; i < 40; ++i) balls.push_back({u(rng), u(rng), 2 * u(rng), std::pow(4 + std::abs(u(rng)) / 6, 2)});
  std::size_t idx = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++idx) {
        const double x = (i - n / 2) * spacing, y = (j - n / 2) * spacing, z = (k - n / 2) * spacing;
        double v = -1000;
        if ((x * x) / (110.0 * 110) + (y * y) / (85.0 * 85) <= 1) {
          v = 40;
          for (const Ball& b : balls)
            if ((x - b.x) * (x - b.x) + (y - b.y) * (y - b.y) + (z - b.z) * (z - b.z) <= b.r2) v = 1000;
        }
        f.voxels[idx] = static_cast<int16_t>(std::lround(v + noise(rng)));
      }
  picking::VolumeView& view = f.scene.volume;
  view.voxels = f.voxels.data();
  view.type = core::VoxelType::Int16;
  view.grid.dims = {n, n, n};
  view.grid.spacingMm = {spacing, spacing, spacing};
  view.grid.originLps = {-128, -128, -128};
  f.scene.tf = picking::preset("ct-bone");
  f.scene.sampleDistanceMm = 0.5;
  f.picker = std::make_unique<picking::Picker>(f.scene);
  f.frame = picking::indexFrame(view);
  f.rays[0] = picking::randomRaysThroughVolume(view, 4096, picking::RayDirections::AxisAligned);
  f.rays[1] = picking::randomRaysThroughVolume(view, 4096, picking::RayDirections::Oblique);
}

void BM_Pick(benchmark::State& state, picking::Method method, int directions) {
  const Fixture& f = fixture();
  picking::PickOptions o;
  o.method = method;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.picker->pick(f.rays[directions][i], o).s);
    i = (i + 1) % f.rays[directions].size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_TouchOnly(benchmark::State& state, int directions) {
  const Fixture& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto seg = picking::clipRay(f.scene, f.frame, f.rays[directions][i]);
    benchmark::DoNotOptimize(seg ? picking::touchRay(f.scene, f.frame, *seg) : 0.0);
    i = (i + 1) % f.rays[directions].size();
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

int main(int argc, char** argv) {
  return bench::gbenchMain(argc, argv, fixture().size, [](int size) {
    fixture().size = size;
    build(fixture());
    std::vector<benchmark::internal::Benchmark*> registered;
    const char* dirNames[] = {"axis", "oblique"};
    for (int d = 0; d < 2; ++d) {
      registered.push_back(
          benchmark::RegisterBenchmark((std::string("touch_only/") + dirNames[d]).c_str(), BM_TouchOnly, d));
      for (picking::Method m : {picking::Method::Wysiwyp, picking::Method::FirstHit, picking::Method::Threshold,
                                picking::Method::Isovalue, picking::Method::MaxValue,
                                picking::Method::MaxContribution})
        registered.push_back(benchmark::RegisterBenchmark(
            (std::string(picking::methodName(m)) + "/" + dirNames[d]).c_str(), BM_Pick, m, d));
    }
    return registered;
  });
}
