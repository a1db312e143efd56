// Oblique reslice time (docs/performance.md, "Oblique planes and slabs"): the workstation's
// own render::PlaneReslice on a 512x512x300 int16 CT-sized volume (0.7 x 0.7 x 1 mm), a
// 512 x 512 plane through its centre. Baseline in the same run: the thin oblique plane (the
// slabs' ratios are against it); the axial plane beside it shows VTK's fast path for planes
// on the voxel grid. Last row: one step of a crosshair drag in the axial pane without the
// drawing (the frame rotates by 1 degree, the coronal and sagittal panes reslice). Median of --runs, each a fresh plane (a new position along the
// normal, as scrolling), wall time and the process's CPU time (all threads).
//   bench_reslice [--size N] [--slices N] [--runs N]   (defaults 512 300 15)
//   bench_reslice --smoke                               (ctest: 64x64x40, 2 runs)
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_timing.h"
#include "bench/bench_args.h"
#include "render/oblique_frame.h"
#include "render/plane_reslice.h"

namespace {

using bench::Clock;
using bench::median;

using render::Vec3;

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Smooth structure at every scale (so interpolation is not trivially constant), in HU.
std::shared_ptr<io::Volume> makeVolume(int n, int slices) {
  auto v = std::make_shared<io::Volume>();
  v->grid.dims = {n, n, slices};
  v->grid.spacingMm = {0.7, 0.7, 1.0};
  v->grid.originLps = {-0.35 * (n - 1), -0.35 * (n - 1), -0.5 * (slices - 1)};
  v->modality = "CT";
  v->int16Voxels.resize(static_cast<size_t>(n) * n * slices);
  for (int k = 0; k < slices; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        v->int16Voxels[i + static_cast<size_t>(n) * (j + static_cast<size_t>(n) * k)] = static_cast<int16_t>(
            400 * std::sin(0.05 * i) * std::cos(0.07 * j) + 300 * std::sin(0.09 * k + 0.01 * i) - 200);
  return v;
}

struct Timing {
  double wallMs = 0, cpuMs = 0;
};

Timing timeReslice(render::PlaneReslice& reslice, const render::SlicePlane& plane, const render::Slab& slab, int runs) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < runs; ++r) {
    reslice.setPlane(render::movedAlongNormal(plane, 0.5 * r), slab);
    const double c0 = cpuSeconds();
    const auto t0 = Clock::now();
    const render::SliceImage image = reslice.image();
    wall.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
    cpu.push_back(1e3 * (cpuSeconds() - c0));
    if (image.values.empty()) std::abort();
  }
  return {median(wall), median(cpu)};
}

}  // namespace

int main(int argc, char** argv) {
  int n = 512, slices = 300, runs = 15;
  try {
    for (bench::Args args(argc, argv); args.next();) {
      if (args.is("--smoke")) {
        n = 64;
        slices = 40;
        runs = 2;
      } else if (args.is("--size")) {
        n = std::stoi(args.value());
      } else if (args.is("--slices")) {
        slices = std::stoi(args.value());
      } else if (args.is("--runs")) {
        runs = std::stoi(args.value());
      } else {
        args.unknown();
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  if (n < 8 || slices < 8 || runs < 1) {
    std::fprintf(stderr, "error: --size and --slices must be at least 8, --runs at least 1\n");
    return 2;
  }
  const auto volume = makeVolume(n, slices);
  render::PlaneReslice reslice;
  reslice.setVolume(render::wrapVolume(volume));
  const int side = std::min(n, 512);
  const render::SlicePlane axial = render::makeSlicePlane({0, 0, 0}, {0, 0, 1}, std::nullopt, side, side, 0.7);
  const render::SlicePlane oblique = render::makeSlicePlane({0, 0, 0}, {0.3, -0.5, 0.8}, std::nullopt, side, side, 0.7);
  const double slabMm = std::min(20.0, 0.5 * slices);
  struct Row {
    const char* name;
    const render::SlicePlane* plane;
    render::Slab slab;
  };
  const Row rows[] = {{"oblique plane (baseline)", &oblique, {}},
                      {"axial plane", &axial, {}},
                      {"oblique MIP slab", &oblique, {slabMm, render::SlabMode::Mip}},
                      {"oblique mean slab", &oblique, {slabMm, render::SlabMode::Mean}},
                      {"axial MIP slab", &axial, {slabMm, render::SlabMode::Mip}}};
  std::printf("volume %dx%dx%d int16 (0.7 x 0.7 x 1 mm), image %dx%d at 0.7 mm, slab %.0f mm (%d samples), %d runs\n",
              n, n, slices, side, side, slabMm, render::slabSampleCount(slabMm, 0.35), runs);
  std::printf("%-24s %10s %10s %10s\n", "reslice", "wall ms", "cpu ms", "x oblique");
  double baseline = 0;
  for (const Row& row : rows) {
    const Timing t = timeReslice(reslice, *row.plane, row.slab, runs);
    if (baseline == 0) baseline = t.wallMs;
    std::printf("%-24s %10.1f %10.1f %10.2f\n", row.name, t.wallMs, t.cpuMs, t.wallMs / baseline);
  }
  // A crosshair drag step: rotate, then the two other panes' planes are resliced.
  render::ObliqueFrame frame;
  render::PlaneReslice coronal, sagittal;
  coronal.setVolume(render::wrapVolume(volume));
  sagittal.setVolume(render::wrapVolume(volume));
  std::vector<double> wall, cpu;
  for (int r = 0; r < runs; ++r) {
    const double c0 = cpuSeconds();
    const auto t0 = Clock::now();
    frame.rotate(render::MprPane::Axial, 1.0);
    coronal.setPlane(frame.plane(render::MprPane::Coronal, {0, 0, 0}, side, side, 0.7));
    sagittal.setPlane(frame.plane(render::MprPane::Sagittal, {0, 0, 0}, side, side, 0.7));
    if (coronal.image().values.empty() || sagittal.image().values.empty()) std::abort();
    wall.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
    cpu.push_back(1e3 * (cpuSeconds() - c0));
  }
  const Timing step{median(wall), median(cpu)};
  std::printf("%-24s %10.1f %10.1f %10.2f\n", "rotation step, 2 panes", step.wallMs, step.cpuMs, step.wallMs / baseline);
  return 0;
}
