// Compressed pixels are decoded in a child process (io/isolated_decode.h): a codec that aborts,
// crashes, hangs or fails must become one io::Error naming the file, with the process and
// what it holds intact, and intact files must still decode to the right values.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "io/isolated_decode.h"
#include "io/series.h"
#include "tests/io/data_paths.h"
#include "phantom/dicom_writer.h"
#include "tests/reliability/dicom_edit.h"

namespace {

namespace fs = std::filesystem;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::Error& e) {
    return e.what();
  }
  return "(no error)";
}

// A child whose work is chosen by the request: "fill N" writes N + i to byte i.
io::detail::IsolatedDecoder::Work testWork() {
  return [](const std::string& request, unsigned char* out, size_t bytes) {
    if (request.rfind("fill ", 0) == 0) {
      const int base = std::stoi(request.substr(5));
      for (size_t i = 0; i < bytes; ++i) out[i] = static_cast<unsigned char>(base + int(i));
    } else if (request == "abort") {
      std::fputs("codec.hxx:782: Assertion `0' failed.\n", stderr);
      std::abort();
    } else if (request == "segv") {
      std::raise(SIGSEGV);
    } else if (request == "throw") {
      throw io::Error("truncated pixel data in 'x'");
    } else if (request == "exit") {
      ::_exit(3);
    } else if (request == "hang") {
      std::this_thread::sleep_for(std::chrono::seconds(60));
    }
  };
}

std::string errorOf(io::detail::IsolatedDecoder& d, const std::string& request, double timeoutS = 30) {
  return errorOf([&] { d.decode(request, 64, "/some/file.dcm", "Test Codec", timeoutS); });
}

bool filled(io::detail::IsolatedDecoder& d, int base, size_t bytes) {
  const unsigned char* out = d.decode("fill " + std::to_string(base), bytes, "/some/file.dcm", "Test Codec", 30);
  for (size_t i = 0; i < bytes; ++i)
    if (out[i] != static_cast<unsigned char>(base + int(i))) return false;
  return true;
}

TEST(CodecIsolation, BytesWrittenByTheChildReachTheParentRequestAfterRequest) {
  io::detail::IsolatedDecoder d(testWork());
  EXPECT_TRUE(filled(d, 1, 64));
  EXPECT_TRUE(filled(d, 7, 3 << 20));  // more than the shared memory held: it grows
  EXPECT_TRUE(filled(d, 9, 100));      // and shrinks back
}

// The child dies with the thread that forked it (a loading thread that has finished, as the
// start-up prefetch's does): the next request gets a new child, not an error.
TEST(CodecIsolation, AChildWhoseThreadHasEndedIsReplacedNotAnError) {
  io::detail::IsolatedDecoder d(testWork());
  std::thread([&] { EXPECT_TRUE(filled(d, 4, 64)); }).join();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // its SIGKILL has arrived
  bool ok = false;
  EXPECT_EQ(errorOf([&] { ok = filled(d, 6, 64); }), "(no error)");
  EXPECT_TRUE(ok);
}

TEST(CodecIsolation, AnAbortBecomesAnErrorNamingFileCodecAndAssertion) {
  io::detail::IsolatedDecoder d(testWork());
  const std::string e = errorOf(d, "abort");
  EXPECT_NE(e.find("cannot decode '/some/file.dcm' (Test Codec)"), std::string::npos) << e;
  EXPECT_NE(e.find("SIGABRT"), std::string::npos) << e;
  EXPECT_NE(e.find("Assertion `0' failed."), std::string::npos) << e;  // the child's last stderr line
  EXPECT_TRUE(filled(d, 5, 64)) << "a fresh child must take over after a crash";
}

TEST(CodecIsolation, ACrashBecomesAnError) {
  io::detail::IsolatedDecoder d(testWork());
  const std::string e = errorOf(d, "segv");
  EXPECT_NE(e.find("SIGSEGV"), std::string::npos) << e;
  EXPECT_EQ(e.find("Assertion"), std::string::npos) << "stale stderr from another request: " << e;
}

TEST(CodecIsolation, AThrownErrorKeepsItsMessageAndTheChild) {
  io::detail::IsolatedDecoder d(testWork());
  EXPECT_EQ(errorOf(d, "throw"), "truncated pixel data in 'x'");
  EXPECT_TRUE(filled(d, 2, 64));
}

TEST(CodecIsolation, AnExitWithoutResultBecomesAnError) {
  io::detail::IsolatedDecoder d(testWork());
  const std::string e = errorOf(d, "exit");
  EXPECT_NE(e.find("exit status 3"), std::string::npos) << e;
}

TEST(CodecIsolation, AHangIsStoppedAtTheTimeLimit) {
  io::detail::IsolatedDecoder d(testWork());
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = errorOf(d, "hang", 0.5);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(e.find("time limit (0.5 s)"), std::string::npos) << e;
  EXPECT_LT(s, 30.0) << "the hung child was not stopped";  // a bound on a hang, not a speed check
  EXPECT_TRUE(filled(d, 3, 64));
}

TEST(CodecIsolation, TheTimeLimitGrowsWithTheDecodedSize) {
  EXPECT_GE(io::detail::isolatedDecodeTimeoutS(0), 30.0);
  EXPECT_GT(io::detail::isolatedDecodeTimeoutS(size_t(1) << 30), io::detail::isolatedDecodeTimeoutS(size_t(1) << 20));
}

TEST(CodecIsolation, GdcmJpegCodecAbortIsAnErrorAndTheNextLoadWorks) {
  const std::string dir = iotest::scratchFolder("codec-isolation");
  core::Grid g;
  g.dims = {16, 12, 3};
  phantom::Voxels v;
  v.grid = g;
  for (int64_t i = 0; i < g.voxelCount(); ++i) v.int16Voxels.push_back(int16_t(i % 97 * 13 - 300));
  phantom::SeriesOptions o;
  o.transferSyntax = phantom::TransferSyntax::JpegLossless;
  phantom::writeSeries(v, o, dir + "/good");
  phantom::writeSeries(v, o, dir + "/bad");
  std::vector<std::string> bad;
  for (const auto& e : fs::directory_iterator(dir + "/bad")) bad.push_back(e.path().string());
  std::sort(bad.begin(), bad.end());
  reliability::insertStrayBytesBeforeJpegScan(bad[1]);  // GDCM's JPEG16 codec asserts on it

  const std::string e = errorOf([&] { io::loadSeries(io::scanFolder(dir + "/bad").at(0)); });
  EXPECT_NE(e.find("cannot decode '" + bad[1] + "'"), std::string::npos) << e;
  EXPECT_NE(e.find("1.2.840.10008.1.2.4.70"), std::string::npos) << e;
  EXPECT_NE(e.find("SIGABRT"), std::string::npos) << e;

  // Same process, straight after: an intact JPEG series decodes to exactly the written values.
  const auto good = io::loadSeries(io::scanFolder(dir + "/good").at(0));
  ASSERT_EQ(good->type, core::VoxelType::Int16);
  ASSERT_EQ(good->int16Voxels.size(), v.int16Voxels.size());
  EXPECT_TRUE(std::equal(v.int16Voxels.begin(), v.int16Voxels.end(), good->int16Voxels.begin()));
}

}  // namespace
