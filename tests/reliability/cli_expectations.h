// Shared checks for sightline-cli runs on broken input: ended on its own, in time, with a
// clear message, no sanitizer report.
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/reliability/broken_corpus.h"
#include "tests/reliability/process_runner.h"

namespace reliability {

// The executable under test and a per-test scratch folder (emptied first).
std::string cliPath();
std::string scratchFolder(const std::string& name);

// Runs sightline-cli with args under the standard time limit (generous for ASan builds).
ProcessResult runCli(const std::vector<std::string>& args, uint64_t addressSpaceBytes = 0);

// The process ended by itself within the limit, without a crash or a sanitizer report.
::testing::AssertionResult endedCleanly(const ProcessResult& r);

// Error: non-zero exit and exactly one "error: " line, matching `message`.
::testing::AssertionResult failedWith(const ProcessResult& r, const std::string& message);

// Exit 0 and a "warning:" line (stdout or stderr) matching `message`.
::testing::AssertionResult warnedWith(const ProcessResult& r, const std::string& message);

}  // namespace reliability
