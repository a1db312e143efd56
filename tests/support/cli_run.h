// sightline-cli as a child process for tests: the executable of this build, run with an
// argv (no shell, no quoting), and the check that it ended by itself.
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/process_runner.h"

namespace testsupport {

// The sightline-cli built alongside the tests.
std::string cliPath();

// Runs sightline-cli with `args` (everything after the program name). The default 60 s
// limit is ample for the small inputs tests give it, even under ASan on a loaded machine.
ProcessResult runCli(const std::vector<std::string>& args, const ProcessLimits& limits = {});

// It called exit() within the time limit (any exit code); otherwise fails with summary().
::testing::AssertionResult exitedInTime(const ProcessResult& r);

}  // namespace testsupport
