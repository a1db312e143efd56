// The main of each lean program behind the sightline-cli dispatcher (cli/main.cpp): it gets
// the dispatcher's argv unchanged, so argv[1] is the command and the rest its arguments.
#pragma once
#include <initializer_list>

#include "cli/commands.h"

namespace cli {

struct ProgramCommand {
  const char* name;
  int (*run)(const Args&);
};

// Runs the command named by argv[1]; an exception becomes one "error: ..." line and exit 1,
// an unknown command exit 2. `--version` prints `program` and the version: the start-up
// benchmarks run it (docs/performance.md).
int programMain(int argc, char** argv, const char* program, std::initializer_list<ProgramCommand> commands);

}  // namespace cli
