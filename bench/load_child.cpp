// bench_load's Sightline reader, in a process that links only io (as `sightline-cli info`
// does), so the measured start-up is the product's:
//   bench_load_child --load DIR       scan and load the first series; prints "SECONDS VOXELS"
//   bench_load_child --isolation DIR  what isolating the codecs costs (see isolationOverhead)
//   bench_load_child --fill BYTES     the fresh-memory floor (see fill); prints "SECONDS"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench_timing.h"
#include "io/isolated_decode.h"
#include "io/parallel_for.h"
#include "io/series.h"
#include "io/voxel_allocator.h"

namespace {

using bench::Clock;
using bench::secondsSince;
using bench::median;

int load(const std::string& dir) {
  const auto t0 = Clock::now();
  const auto series = io::scanFolder(dir);
  const auto volume = io::loadSeries(series.at(0));
  const double s = secondsSince(t0);
  std::printf("%.6f %lld\n", s, static_cast<long long>(volume->voxelCount()));
  return 0;
}

// What any reader that holds the volume must pay and `cat` never does: the loader's own
// voxel buffer (io::VoxelVector: huge pages, faulted in on every core) of the stored size,
// each slice-sized block then written once on the loader's threads, as pread does, with no
// file read. On a VM whose freed memory goes back to the host, this is where fresh memory
// costs (docs/performance.md, "Loading").
int fill(const std::string& bytesText) {
  const size_t bytes = std::stoull(bytesText), block = size_t(512) * 512 * 2;
  const auto t0 = Clock::now();
  io::VoxelVector<unsigned char> voxels(bytes);
  const size_t blocks = (bytes + block - 1) / block;
  io::detail::parallelFor(blocks, [&](size_t b) {
    const size_t from = b * block;
    std::fill(voxels.data() + from, voxels.data() + std::min(bytes, from + block), static_cast<unsigned char>(b));
  }, [](double) { return true; });
  const double s = secondsSince(t0);
  std::printf("%.6f %d\n", s, int(voxels[bytes / 2]));
  return 0;
}

// What isolating the codecs costs: starting a decoder child (fork), and one request to a
// running child (shared memory, socket round trip) that only writes one slice's bytes, timed
// while this process holds the loaded volume, as the workstation does. Prints both medians
// in milliseconds.
int isolationOverhead(const std::string& dir) {
  const auto series = io::scanFolder(dir);
  const auto volume = io::loadSeries(series.at(0));
  const size_t sliceBytes = size_t(volume->grid.dims[0] * volume->grid.dims[1]) * 2;
  const io::detail::IsolatedDecoder::Work fill = [](const std::string& request, unsigned char* out, size_t bytes) {
    std::fill(out, out + bytes, static_cast<unsigned char>(request.size()));
  };
  std::vector<double> startMs, requestMs;
  for (int i = 0; i < 20; ++i) {
    io::detail::IsolatedDecoder decoder(fill);
    const auto t0 = Clock::now();
    decoder.decode("x", sliceBytes, dir, "fill", 30);
    startMs.push_back(secondsSince(t0) * 1e3);
    for (int r = 0; r < 10; ++r) {
      const auto t1 = Clock::now();
      const unsigned char* out = decoder.decode(std::string(size_t(r + 1), 'x'), sliceBytes, dir, "fill", 30);
      requestMs.push_back(secondsSince(t1) * 1e3);
      if (out[sliceBytes - 1] != static_cast<unsigned char>(r + 1)) return 1;
    }
  }
  std::printf("%.4f %.4f\n", median(startMs), median(requestMs));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.size() == 2 && args[0] == "--load") return load(args[1]);
    if (args.size() == 2 && args[0] == "--isolation") return isolationOverhead(args[1]);
    if (args.size() == 2 && args[0] == "--fill") return fill(args[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "usage: bench_load_child --load DIR | --isolation DIR | --fill BYTES\n");
  return 2;
}
