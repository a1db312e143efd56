// Placeholder until the owning module lands; replaced by the real command.
#include <cstdio>

#include "cli/commands.h"

int cli::runDemo(const Args&) {
  std::fprintf(stderr, "error: 'demo' is not available yet\n");
  return 1;
}
