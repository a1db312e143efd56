// Where the tests find the real scanner data (../shared/data/README.md): the folder ctest
// passes as SIGHTLINE_DATA (cmake/SightlineTesting.cmake). Tests that need it skip when
// it is unset or absent, e.g. in a fresh clone.
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace testsupport {

// The data folder, or "" when SIGHTLINE_DATA is not set.
inline std::string testDataDir() {
  const char* dir = std::getenv("SIGHTLINE_DATA");
  return dir ? dir : "";
}

// A path inside the data folder ("" when SIGHTLINE_DATA is not set).
inline std::string testData(const std::string& relative) {
  const std::string dir = testDataDir();
  return dir.empty() ? std::string() : (std::filesystem::path(dir) / relative).string();
}

}  // namespace testsupport

// Skips the test when the real data (a path inside the data folder) is not there.
#define SIGHTLINE_REQUIRE_TEST_DATA(relative)                                                    \
  do {                                                                                           \
    if (testsupport::testDataDir().empty())                                                      \
      GTEST_SKIP() << "SIGHTLINE_DATA is not set: run through ctest, or set it to ../shared/data"; \
    if (!std::filesystem::exists(testsupport::testData(relative)))                               \
      GTEST_SKIP() << "real data not found: " << testsupport::testData(relative)                 \
                   << " (see ../shared/data/README.md)";                                         \
  } while (0)
