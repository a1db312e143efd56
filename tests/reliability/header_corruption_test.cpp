// Random byte corruption of DICOM headers, seeded so every failure can be replayed: each
// variant flips bytes between the preamble and the pixel data of every file of a small
// series, then sightline-cli must end cleanly with either a result or one error line,
// and leave the files as they were.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "tests/reliability/broken_corpus.h"
#include "tests/reliability/cli_expectations.h"
#include "tests/reliability/dicom_edit.h"
#include "tests/reliability/folder_hash.h"

namespace reliability {
namespace {

constexpr int kVariants = 32;
constexpr int kFlipsPerFile = 6;

void corruptHeader(const std::string& path, std::mt19937_64& rng) {
  const uint64_t end = pixelDataOffset(path);  // header bytes only: pixels are the fuzzer's job
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  std::uniform_int_distribution<uint64_t> where(128, end - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < kFlipsPerFile; ++i) {
    file.seekp(std::streamoff(where(rng)));
    file.put(char(byte(rng)));
  }
}

class HeaderCorruption : public ::testing::TestWithParam<int> {};

TEST_P(HeaderCorruption, EndsCleanlyWithAResultOrOneErrorLine) {
  const int seed = GetParam();
  const std::string dir = scratchFolder("corrupt-" + std::to_string(seed));
  std::mt19937_64 rng{static_cast<uint64_t>(seed)};
  for (const phantom::WrittenFile& f : writeSmallSeries(dir).files) corruptHeader(f.path, rng);
  const FolderFingerprint before = fingerprint(dir);

  std::vector<std::vector<std::string>> commands{{"info", dir, "--stats"}};
  if (seed % 4 == 0) {
    commands.push_back({"pick", dir});
    for (const std::string& a : rayThroughSmallSeries()) commands.back().push_back(a);
  }
  for (const auto& args : commands) {
    const ProcessResult r = runCli(args);
    SCOPED_TRACE(args[0] + " on seed " + std::to_string(seed) + "; stdout: " + r.out + "\nstderr: " + r.err);
    ASSERT_TRUE(endedCleanly(r));
    if (r.exitCode != 0) {
      EXPECT_EQ(linesStartingWith(r.err, "error: ").size(), 1u) << r.summary();
    }
  }
  EXPECT_EQ(differences(before, fingerprint(dir)), "");
}

INSTANTIATE_TEST_SUITE_P(Seeded, HeaderCorruption, ::testing::Range(1, kVariants + 1));

}  // namespace
}  // namespace reliability
