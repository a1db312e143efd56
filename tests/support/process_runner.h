// Runs a program as a real child process (argv, no shell) with a wall-clock limit and,
// optionally, a restricted address space, capturing what it prints. Used to drive sightline-cli.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace testsupport {

struct ProcessLimits {
  double timeoutS = 60;
  uint64_t addressSpaceBytes = 0;  // RLIMIT_AS for the child; 0 = unchanged
};

struct ProcessResult {
  bool exited = false;    // ended by exit() (not by a signal, not killed for the time limit)
  int exitCode = -1;
  int signal = 0;         // the signal that ended it, when !exited
  bool timedOut = false;  // killed because it ran past ProcessLimits::timeoutS
  double seconds = 0;
  std::string out, err;

  // One line for test failures: how it ended and the first lines of stderr.
  std::string summary() const;
};

// argv[0] is the program path. Throws std::runtime_error when the child cannot be started.
ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessLimits& limits = {});

// The lines of `text` that start with `prefix` ("error: ", "warning: ").
std::vector<std::string> linesStartingWith(const std::string& text, const std::string& prefix);

}  // namespace testsupport
