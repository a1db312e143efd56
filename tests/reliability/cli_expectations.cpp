#include "tests/reliability/cli_expectations.h"

#include <filesystem>
#include <regex>

namespace reliability {
namespace {

bool matches(const std::string& line, const std::string& pattern) {
  return std::regex_search(line, std::regex(pattern, std::regex::ECMAScript | std::regex::icase));
}

}  // namespace

std::string scratchFolder(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(SIGHTLINE_BINARY_DIR) / "reliability-scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

::testing::AssertionResult endedCleanly(const ProcessResult& r) {
  const auto exited = testsupport::exitedInTime(r);
  if (!exited) return exited;
  for (const char* report : {"Sanitizer", "runtime error:", "terminate called"})
    if (r.err.find(report) != std::string::npos)
      return ::testing::AssertionFailure() << "stderr holds '" << report << "': " << r.err;
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult failedWith(const ProcessResult& r, const std::string& message) {
  const auto clean = endedCleanly(r);
  if (!clean) return clean;
  const auto errors = linesStartingWith(r.err, "error: ");
  if (r.exitCode == 0) return ::testing::AssertionFailure() << "exit 0, expected an error; stdout: " << r.out;
  if (errors.size() != 1) return ::testing::AssertionFailure() << "expected one error line: " << r.summary();
  if (!matches(errors[0], message))
    return ::testing::AssertionFailure() << "'" << errors[0] << "' does not match /" << message << "/";
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult warnedWith(const ProcessResult& r, const std::string& message) {
  const auto clean = endedCleanly(r);
  if (!clean) return clean;
  if (r.exitCode != 0) return ::testing::AssertionFailure() << "expected success with a warning: " << r.summary();
  auto warnings = linesStartingWith(r.out, "warning:");
  for (const std::string& w : linesStartingWith(r.err, "warning:")) warnings.push_back(w);
  for (const std::string& w : warnings)
    if (matches(w, message)) return ::testing::AssertionSuccess();
  ::testing::AssertionResult fail = ::testing::AssertionFailure();
  fail << "no warning matching /" << message << "/ among " << warnings.size() << ":";
  for (const std::string& w : warnings) fail << " [" << w << "]";
  return fail;
}

}  // namespace reliability
