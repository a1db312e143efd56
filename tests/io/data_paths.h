// Where the real data and scratch folders for io tests live.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace iotest {

inline std::string sharedData(const std::string& relative) {
  return (std::filesystem::path(SIGHTLINE_SHARED_DATA) / relative).string();
}

// A fresh, empty folder under the build tree for files a test writes.
inline std::string scratchFolder(const std::string& name) {
  const auto dir = std::filesystem::path(SIGHTLINE_BINARY_DIR) / "io-test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace iotest

// Skips the test when the real data folder (../shared/data) is not there.
#define IOTEST_REQUIRE_DATA(relative)                                                        \
  do {                                                                                       \
    if (!std::filesystem::exists(iotest::sharedData(relative)))                              \
      GTEST_SKIP() << "real data not found: " << iotest::sharedData(relative)                \
                   << " (see ../shared/data/README.md)";                                     \
  } while (0)
