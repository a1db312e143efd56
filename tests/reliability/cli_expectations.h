// Shared checks for sightline-cli runs on broken input: ended on its own, in time, with a
// clear message, no sanitizer report.
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/reliability/broken_corpus.h"
#include "tests/support/cli_run.h"

namespace reliability {

// sightline-cli runs come from the shared test support.
using testsupport::linesStartingWith;
using testsupport::ProcessLimits;
using testsupport::ProcessResult;
using testsupport::runCli;

// A per-test scratch folder (emptied first).
std::string scratchFolder(const std::string& name);

// The process ended by itself within the limit, without a crash or a sanitizer report.
::testing::AssertionResult endedCleanly(const ProcessResult& r);

// Error: non-zero exit and exactly one "error: " line, matching `message`.
::testing::AssertionResult failedWith(const ProcessResult& r, const std::string& message);

// Exit 0 and a "warning:" line (stdout or stderr) matching `message`.
::testing::AssertionResult warnedWith(const ProcessResult& r, const std::string& message);

}  // namespace reliability
