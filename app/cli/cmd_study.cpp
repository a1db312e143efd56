// Placeholder until the owning module lands; replaced by the real command.
#include <cstdio>

#include "cli/commands.h"

int cli::runStudy(const Args&) {
  std::fprintf(stderr, "error: 'study' is not available yet\n");
  return 1;
}
