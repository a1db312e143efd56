// Segmenting a ~30 ml structure in a 512^3 CT (docs/performance.md, "Segmentation"): a
// contrast sphere (r 19.3 mm, 300 HU) in soft tissue, touching a bone slab, 0.7 mm voxels,
// 2x2x2 partial volume and 20 HU noise; the grow from a seed (range estimate, opening,
// label map), the surface and the quantities, medians of --repeat runs.
//   bench_segment [--size N] [--repeat R] [--smoke]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bench_timing.h"
#include "phantom/model.h"
#include "phantom/voxelize.h"
#include "segment/grow.h"
#include "segment/measure.h"
#include "segment/mesh.h"

int main(int argc, char** argv) {
  int size = 512, repeat = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--size" && i + 1 < argc) size = std::atoi(argv[++i]);
    else if (a == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[++i]);
    else if (a == "--smoke") size = 96, repeat = 1;
    else {
      std::fprintf(stderr, "usage: bench_segment [--size N] [--repeat R] [--smoke]\n");
      return 2;
    }
  }
  const double spacing = 0.7, radius = 19.3;
  core::Grid g;
  g.dims = {size, size, size};
  g.spacingMm = {spacing, spacing, spacing};
  const double half = 0.5 * (size - 1) * spacing;
  g.originLps = {-half, -half, -half};
  phantom::Phantom p;
  p.backgroundValue = 40;
  const double r = size == 512 ? radius : std::min(radius, 0.3 * half);
  p.add(phantom::Sphere{{0, 0, 0}, r}, 300, "vessel");
  p.add(phantom::Box{{r, -half, -half}, {half, half, half}}, 700, "bone");
  phantom::VoxelizeOptions o;
  o.supersample = 2;
  o.noiseSigma = 20;
  auto t0 = bench::Clock::now();
  const phantom::Voxels v = phantom::voxelize(p, g, o);
  const double makeSeconds = bench::secondsSince(t0);
  const core::VolumeView view{v.int16Voxels.data(), core::VoxelType::Int16, core::Rescale{}, g};

  std::vector<double> growS, meshS, measureS;
  segment::GrowResult grown;
  segment::Quantities q;
  size_t triangles = 0;
  for (int run = 0; run < repeat; ++run) {
    t0 = bench::Clock::now();
    grown = segment::grow(view, {-3, 2, 1});
    growS.push_back(bench::secondsSince(t0));
    t0 = bench::Clock::now();
    const segment::Mesh mesh = segment::labelSurface(grown.labels, 1, 0.5, &grown.box);
    meshS.push_back(bench::secondsSince(t0));
    t0 = bench::Clock::now();
    q = segment::measure(grown.labels, 1, view, &mesh, &grown.box);
    measureS.push_back(bench::secondsSince(t0));
    triangles = mesh.triangles.size();
  }
  const double truthMl = 4.0 / 3.0 * M_PI * r * r * r / 1000;
  std::printf(
      "{\"size\": %d, \"spacing_mm\": %.2f, \"phantom_s\": %.2f, \"volume_ml\": %.3f, \"truth_ml\": %.3f, "
      "\"voxels\": %lld, \"triangles\": %zu, \"grow_s\": %.4f, \"surface_s\": %.4f, \"measure_s\": %.4f, "
      "\"total_s\": %.4f, \"repeat\": %d}\n",
      size, spacing, makeSeconds, q.volumeMl, truthMl, (long long)q.voxels, triangles, bench::median(growS),
      bench::median(meshS), bench::median(measureS),
      bench::median(growS) + bench::median(meshS) + bench::median(measureS), repeat);
  return 0;
}
