// Phantom generator speed: voxelizing (row painting vs. a per-voxel valueAt baseline) and
// writing series in each transfer syntax. Figures go to docs/performance.md.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "phantom/anatomy.h"
#include "phantom/dicom_writer.h"

namespace phantom {
namespace {

core::Grid cubeGrid(int n) {
  core::Grid g;
  g.dims = {n, n, n};
  const double spacing = 384.0 / n;
  g.spacingMm = {spacing, spacing, 320.0 / n};
  g.originLps = {-192 + spacing / 2, -192 + spacing / 2, -160};
  return g;
}

// Baseline: evaluate valueAt at every voxel centre, one thread.
void BM_VoxelizeNaive(benchmark::State& state) {
  const Phantom p = demoAnatomy();
  const core::Grid g = cubeGrid(static_cast<int>(state.range(0)));
  std::vector<float> out(g.voxelCount());
  for (auto _ : state) {
    int64_t n = 0;
    for (int k = 0; k < g.dims[2]; ++k)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i) out[n++] = static_cast<float>(p.valueAt(g.indexToLps(i, j, k)));
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * g.voxelCount());
}
BENCHMARK(BM_VoxelizeNaive)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

// args: grid size, supersample, threads
void BM_Voxelize(benchmark::State& state) {
  const Phantom p = demoAnatomy();
  const core::Grid g = cubeGrid(static_cast<int>(state.range(0)));
  VoxelizeOptions o;
  o.supersample = static_cast<int>(state.range(1));
  o.threads = static_cast<int>(state.range(2));
  for (auto _ : state) benchmark::DoNotOptimize(voxelize(p, g, o).int16Voxels.data());
  state.SetItemsProcessed(state.iterations() * g.voxelCount());
}
BENCHMARK(BM_Voxelize)
    ->Args({64, 1, 1})
    ->Args({128, 1, 1})
    ->Args({256, 1, 1})
    ->Args({256, 1, 2})
    ->Args({256, 2, 2})
    ->Unit(benchmark::kMillisecond);

void BM_DemoStudy(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(demoStudy().int16Voxels.data());
}
BENCHMARK(BM_DemoStudy)->Unit(benchmark::kMillisecond);

// Writes 16 demo-sized slices (256 x 256) per iteration in the given transfer syntax.
void BM_WriteSeries(benchmark::State& state) {
  core::Grid g = demoGrid();
  g.dims[2] = 16;
  const Voxels v = voxelize(demoAnatomy(), g, {});
  SeriesOptions o;
  o.transferSyntax = static_cast<TransferSyntax>(state.range(0));
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sightline-phantom-bench-" + std::to_string(getpid()));
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    benchmark::DoNotOptimize(writeSeries(v, o, dir.string()).files.size());
  }
  std::filesystem::remove_all(dir);
  state.SetLabel(transferSyntaxUid(o.transferSyntax));
  state.SetBytesProcessed(state.iterations() * g.voxelCount() * 2);
}
BENCHMARK(BM_WriteSeries)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace phantom

BENCHMARK_MAIN();
