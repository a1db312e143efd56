// Absurd Rows/Columns/NumberOfFrames must be refused before anything is allocated: run
// sightline-cli under a 1 GiB address space (RLIMIT_AS) where a volume of the size the
// header claims (gigabytes, yet less than this machine's memory) could never be allocated.
// A refusal then reads as a clear error, an attempt as bad_alloc or a kill.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/reliability/broken_corpus.h"
#include "tests/reliability/cli_expectations.h"
#include "tests/reliability/dicom_edit.h"

#if defined(__SANITIZE_ADDRESS__)
#define SIGHTLINE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SIGHTLINE_ASAN 1
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define SIGHTLINE_TSAN 1
#endif

namespace reliability {
namespace {

// The default time limit under a 1 GiB RLIMIT_AS.
ProcessLimits restricted() {
  ProcessLimits limits;
  limits.addressSpaceBytes = uint64_t(1) << 30;
  return limits;
}

class RestrictedAddressSpace : public ::testing::Test {
 protected:
  void SetUp() override {
#ifdef SIGHTLINE_ASAN
    GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space; RLIMIT_AS runs in the plain build";
#endif
#ifdef SIGHTLINE_TSAN
    GTEST_SKIP() << "ThreadSanitizer maps its shadow and allocator at fixed terabyte ranges; RLIMIT_AS runs in the plain build";
#endif
  }
};

TEST_F(RestrictedAddressSpace, UndamagedSeriesLoadsWithinTheLimit) {
  const std::string dir = scratchFolder("as-control");
  writeSmallSeries(dir);
  const ProcessResult r = runCli({"info", dir, "--stats"}, restricted());
  ASSERT_TRUE(endedCleanly(r));
  EXPECT_EQ(r.exitCode, 0) << r.summary();
}

// 40000 x 40000 x 8 int16 = 25.6 GB claimed, 512 bytes of pixel data per file.
TEST_F(RestrictedAddressSpace, AbsurdRowsAndColumnsAreRefusedBeforeAllocating) {
  const std::string dir = scratchFolder("as-rows-columns");
  for (const phantom::WrittenFile& f : writeSmallSeries(dir).files) {
    setElement(f.path, core::tag::Rows, "US", "40000");
    setElement(f.path, core::tag::Columns, "US", "40000");
  }
  const ProcessResult r = runCli({"info", dir, "--stats"}, restricted());
  EXPECT_TRUE(failedWith(r, "inconsistent pixel data|does not fit"));
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
}

// A single 16 x 16 x 1 file that claims 2^31 - 1 frames (more than 2 TB of pixels).
TEST_F(RestrictedAddressSpace, AbsurdNumberOfFramesIsRefusedBeforeAllocating) {
  const std::string dir = scratchFolder("as-frames");
  const auto files = writeSmallSeries(dir).files;
  for (size_t i = 1; i < files.size(); ++i) std::filesystem::remove(files[i].path);
  setElement(files[0].path, core::tag::NumberOfFrames, "IS", "2147483647");
  const ProcessResult r = runCli({"info", dir, "--stats"}, restricted());
  EXPECT_TRUE(failedWith(r, "no image series"));
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
}

// One frame of 30000 x 30000 (1.8 GB as int16) that the file's pixel data cannot back.
TEST_F(RestrictedAddressSpace, OneHugeFrameIsRefusedBeforeAllocating) {
  const std::string dir = scratchFolder("as-one-frame");
  const auto files = writeSmallSeries(dir).files;
  for (size_t i = 1; i < files.size(); ++i) std::filesystem::remove(files[i].path);
  setElement(files[0].path, core::tag::Rows, "US", "30000");
  setElement(files[0].path, core::tag::Columns, "US", "30000");
  const ProcessResult r = runCli({"info", dir, "--stats"}, restricted());
  EXPECT_TRUE(failedWith(r, "inconsistent pixel data|does not fit"));
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace reliability
