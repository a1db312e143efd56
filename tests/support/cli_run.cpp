#include "tests/support/cli_run.h"

namespace testsupport {

std::string cliPath() { return SIGHTLINE_CLI; }

ProcessResult runCli(const std::vector<std::string>& args, const ProcessLimits& limits) {
  std::vector<std::string> argv{cliPath()};
  argv.insert(argv.end(), args.begin(), args.end());
  return runProcess(argv, limits);
}

::testing::AssertionResult exitedInTime(const ProcessResult& r) {
  if (r.exited) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << r.summary();
}

}  // namespace testsupport
