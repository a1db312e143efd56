// Trace and curved-reformation benchmark (docs/performance.md, "Trace and CPR"): a 512^3 int16
// CT-like volume (0.5 mm voxels, soft tissue with noise) holding a tortuous 3 mm contrast
// vessel across it and a thicker, fainter one crossing in front, ct-angio, sample distance
// 0.5 mm. Measured: one mouse move of the trace (Tracer::add) beside a plain WYSIWYP pick of
// the same ray (the baseline), the curve of a 300-move stroke (thinning, smoothing,
// recentring), and the curved-MPR pane's numerics: a straightened CPR (60 mm wide, 0.5 mm
// pixels) and one cross-section with its measurement.
//   bench_trace [--volume-size=N] [--smoke] [Google Benchmark flags]   (bench/gbench_main.h)
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench/gbench_main.h"
#include "picking/trace.h"
#include "reformat/cross_section.h"
#include "reformat/curved_reformat.h"

namespace {

struct Fixture {
  int size = 512;
  std::vector<int16_t> voxels;
  picking::Scene scene;
  std::unique_ptr<picking::Picker> picker;
  std::vector<picking::Ray> stroke;  // one ray per mouse move
  picking::Polyline curve;           // the stroke's traced curve
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

constexpr double kPi = 3.14159265358979323846;

// The vessel's axis: along x, swinging in y and z (mm, LPS, volume centred on 0).
picking::Vec3 axisAt(double x, double halfMm) {
  return {x, 0.15 * halfMm * std::sin(2 * kPi * x / halfMm), 0.1 * halfMm * std::sin(kPi * x / halfMm)};
}

void build(Fixture& f) {
  const int n = f.size;
  const double spacing = 256.0 / n, half = 128.0;
  f.voxels.resize(std::size_t(n) * n * n);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 12);
  const double r = 3.0, crossR = 8.0;
  std::size_t idx = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++idx) {
        const double x = (i - n / 2) * spacing, y = (j - n / 2) * spacing, z = (k - n / 2) * spacing;
        const picking::Vec3 c = axisAt(x, half);
        // Distance across the axis at this x (the swings are gentle, so it is close to the
        // true distance), with a one-voxel partial-volume ramp at the wall.
        const double d = std::hypot(y - c.y, z - c.z);
        double v = 40;
        const double dCross = std::hypot(x - 10, y + 40);  // along z, 40 mm in front (-y)
        if (dCross < crossR + spacing) v = 40 + 110 * std::min(1.0, (crossR + spacing - dCross) / spacing);
        if (d < r + spacing) v = 40 + 260 * std::min(1.0, (r + spacing - d) / spacing);
        f.voxels[idx] = static_cast<int16_t>(std::lround(v + noise(rng)));
      }
  picking::VolumeView& view = f.scene.volume;
  view.voxels = f.voxels.data();
  view.type = core::VoxelType::Int16;
  view.grid.dims = {n, n, n};
  view.grid.spacingMm = {spacing, spacing, spacing};
  view.grid.originLps = {-half, -half, -half};
  f.scene.tf = picking::preset("ct-angio");
  f.scene.sampleDistanceMm = 0.5;
  f.picker = std::make_unique<picking::Picker>(f.scene);
  // A 300-move stroke along the vessel seen from the front (rays along +y), 1 mm of wobble.
  for (int m = 0; m < 300; ++m) {
    const double x = -0.8 * half + 1.6 * half * m / 299;
    const picking::Vec3 c = axisAt(x, half);
    const double wobble = 0.7 * std::sin(0.21 * m) + 0.3 * std::sin(1.3 * m);
    f.stroke.push_back({{c.x, -400, c.z + wobble}, {0, 1, 0}});
  }
  f.curve = picking::trace(*f.picker, f.stroke).curve;
}

void BM_TraceMove(benchmark::State& state) {
  const Fixture& f = fixture();
  auto tracer = std::make_unique<picking::Tracer>(*f.picker);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracer->add(f.stroke[i]).candidates);
    if (++i == f.stroke.size()) {  // a new stroke
      state.PauseTiming();
      tracer = std::make_unique<picking::Tracer>(*f.picker);
      i = 0;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PlainPick(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.picker->pick(f.stroke[i]).s);
    i = (i + 1) % f.stroke.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_StrokeCurve(benchmark::State& state) {
  const Fixture& f = fixture();
  picking::Tracer tracer(*f.picker);
  for (const picking::Ray& r : f.stroke) tracer.add(r);
  for (auto _ : state) benchmark::DoNotOptimize(tracer.curve().size());
}

void BM_Cpr(benchmark::State& state) {
  const Fixture& f = fixture();
  reformat::CprOptions o;
  o.widthMm = 60;
  o.pixelMm = 0.5;
  for (auto _ : state) benchmark::DoNotOptimize(reformat::curvedReformat(f.scene.volume, f.curve, o).values.data());
  state.counters["length_mm"] = picking::arcLength(f.curve);
}

void BM_CrossSection(benchmark::State& state) {
  const Fixture& f = fixture();
  const double s = 0.5 * picking::arcLength(f.curve);
  for (auto _ : state) benchmark::DoNotOptimize(reformat::crossSection(f.scene.volume, f.curve, s).lumen.areaMm2);
}

}  // namespace

int main(int argc, char** argv) {
  return bench::gbenchMain(argc, argv, fixture().size, [](int size) {
    fixture().size = size;
    build(fixture());
    std::vector<benchmark::internal::Benchmark*> registered;
    for (auto [name, fn] : {std::pair{"trace_move", BM_TraceMove}, {"plain_pick", BM_PlainPick},
                            {"stroke_curve", BM_StrokeCurve}, {"cpr", BM_Cpr}, {"cross_section", BM_CrossSection}})
      registered.push_back(benchmark::RegisterBenchmark(name, fn));
    return registered;
  });
}
