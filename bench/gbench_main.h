// The main of the Google Benchmark programs (bench_pick, bench_trace): --volume-size=N and
// --smoke are theirs, everything else goes to Google Benchmark.
//   --smoke: a 64^3 volume and one iteration per benchmark (the bench-smoke ctests).
#pragma once
#include <benchmark/benchmark.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace bench {

// setUp(volume size) builds the fixture and registers the benchmarks, returning them.
inline int gbenchMain(int argc, char** argv, int volumeSize,
                      const std::function<std::vector<benchmark::internal::Benchmark*>(int size)>& setUp) {
  bool smoke = false;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--smoke") == 0) smoke = true;
    else if (std::strncmp(argv[i], "--volume-size=", 14) == 0) volumeSize = std::stoi(argv[i] + 14);
    else rest.push_back(argv[i]);
  }
  for (benchmark::internal::Benchmark* b : setUp(smoke ? 64 : volumeSize))
    if (smoke) b->Iterations(1);
  int count = static_cast<int>(rest.size());
  benchmark::Initialize(&count, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace bench
