// Scratch folders for io tests; the real data comes from tests/support/test_data.h.
#pragma once
#include <gtest/gtest.h>

#include "tests/support/test_data.h"

#include <filesystem>
#include <string>

namespace iotest {

// A fresh, empty folder under the build tree for files a test writes.
inline std::string scratchFolder(const std::string& name) {
  const auto dir = std::filesystem::path(SIGHTLINE_BINARY_DIR) / "io-test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace iotest
