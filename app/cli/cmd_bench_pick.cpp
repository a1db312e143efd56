// Placeholder until the owning module lands; replaced by the real command.
#include <cstdio>

#include "cli/commands.h"

int cli::runBenchPick(const Args&) {
  std::fprintf(stderr, "error: 'bench_pick' is not available yet\n");
  return 1;
}
