// Loading benchmark: a generated 512x512x300 int16 CT series, warm cache, read by
// Sightline's loader, `cat`, dcm2niix and a plain ITK ImageSeriesReader + GDCMImageIO.
// Each reader runs in its own process so its peak RSS is its own (wait4); the median wall
// time of several runs is reported, with the CPU time (user + system, all threads) that
// stays meaningful on a busy machine, and for the in-process readers the time spent in the
// load call itself. Figures go to docs/performance.md ("Loading").
//
//   bench_load [--size N] [--slices N] [--runs N] [--dir DIR] [--syntax S]   (defaults 512 300 5)
//   bench_load --smoke                                            (ctest: 64x64x20, 1 run)
// --syntax: explicit-le (default), jpeg-lossless, jpeg-ls, jpeg2000 or rle. Compressed files
// are decoded in child processes (io/isolated_decode.h); the cost of one such child is
// measured on its own as well ("decoder child" line).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImage.h>
#include <itkImageSeriesReader.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "io/isolated_decode.h"
#include "io/series.h"
#include "phantom/dicom_writer.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// Child modes: load the series and print the in-process seconds on stdout.
int loadWithSightline(const std::string& dir) {
  const auto t0 = Clock::now();
  const auto series = io::scanFolder(dir);
  const auto volume = io::loadSeries(series.at(0));
  const double s = secondsSince(t0);
  std::printf("%.6f %lld\n", s, static_cast<long long>(volume->voxelCount()));
  return 0;
}

// What isolating the codecs costs: starting a decoder child (fork), and one request to a
// running child (shared memory, socket round trip) that only writes one slice's bytes, timed
// while this process holds the loaded volume, as the workstation does. Prints both medians
// in milliseconds.
int isolationOverhead(const std::string& dir) {
  const auto series = io::scanFolder(dir);
  const auto volume = io::loadSeries(series.at(0));
  const size_t sliceBytes = size_t(volume->grid.dims[0] * volume->grid.dims[1]) * 2;
  const io::detail::IsolatedDecoder::Work fill = [](const std::string& request, unsigned char* out, size_t bytes) {
    std::fill(out, out + bytes, static_cast<unsigned char>(request.size()));
  };
  std::vector<double> startMs, requestMs;
  for (int i = 0; i < 20; ++i) {
    io::detail::IsolatedDecoder decoder(fill);
    const auto t0 = Clock::now();
    decoder.decode("x", sliceBytes, dir, "fill", 30);
    startMs.push_back(secondsSince(t0) * 1e3);
    for (int r = 0; r < 10; ++r) {
      const auto t1 = Clock::now();
      const unsigned char* out = decoder.decode(std::string(size_t(r + 1), 'x'), sliceBytes, dir, "fill", 30);
      requestMs.push_back(secondsSince(t1) * 1e3);
      if (out[sliceBytes - 1] != static_cast<unsigned char>(r + 1)) return 1;
    }
  }
  std::printf("%.4f %.4f\n", median(startMs), median(requestMs));
  return 0;
}

int loadWithItk(const std::string& dir) {
  const auto t0 = Clock::now();
  using Image = itk::Image<int16_t, 3>;
  auto names = itk::GDCMSeriesFileNames::New();
  names->SetDirectory(dir);
  auto reader = itk::ImageSeriesReader<Image>::New();
  reader->SetImageIO(itk::GDCMImageIO::New());
  reader->SetFileNames(names->GetInputFileNames());
  reader->Update();
  const double s = secondsSince(t0);
  std::printf("%.6f %lld\n", s, static_cast<long long>(reader->GetOutput()->GetLargestPossibleRegion().GetNumberOfPixels()));
  return 0;
}

struct Run {
  double wallSeconds = 0, innerSeconds = -1, secondValue = -1, cpuSeconds = 0;
  double peakMiB = 0;
  bool ok = false;
};

// Runs argv in a child; stdout (for inner timing) captured through a pipe.
Run runChild(const std::vector<std::string>& argv) {
  int pipeFds[2];
  if (::pipe(pipeFds) != 0) return {};
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(pipeFds[1], STDOUT_FILENO);
    ::close(pipeFds[0]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    std::_Exit(127);
  }
  ::close(pipeFds[1]);
  std::string out;
  char buf[256];
  for (ssize_t n; (n = ::read(pipeFds[0], buf, sizeof buf)) > 0;) out.append(buf, size_t(n));
  ::close(pipeFds[0]);
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Run r;
  r.wallSeconds = secondsSince(t0);
  r.peakMiB = double(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  r.cpuSeconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  r.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  double inner = 0;
  double second = 0;
  const int values = std::sscanf(out.c_str(), "%lf %lf", &inner, &second);
  if (values >= 1) r.innerSeconds = inner;
  if (values == 2) r.secondValue = second;
  return r;
}


void writeSeriesIfMissing(const std::string& dir, int size, int slices, phantom::TransferSyntax syntax) {
  if (fs::exists(dir) && size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())) == size_t(slices)) return;
  fs::remove_all(dir);
  phantom::Voxels v;
  v.grid.dims = {size, size, slices};
  v.grid.spacingMm = {0.7, 0.7, 1.0};
  v.int16Voxels.resize(size_t(v.grid.voxelCount()));
  for (size_t n = 0; n < v.int16Voxels.size(); ++n) v.int16Voxels[n] = int16_t(int(n % 4001) - 1000);
  phantom::SeriesOptions o;
  o.rescaleIntercept = -1024;
  o.signedPixels = false;
  o.bitsStored = 12;
  o.transferSyntax = syntax;
  phantom::writeSeries(v, o, dir);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--child-sightline") return loadWithSightline(args[1]);
  if (args.size() == 2 && args[0] == "--child-itk") return loadWithItk(args[1]);
  if (args.size() == 2 && args[0] == "--child-isolation") return isolationOverhead(args[1]);
  int size = 512, slices = 300, runs = 5;
  std::string dir, syntaxName = "explicit-le";
  const std::vector<std::pair<std::string, phantom::TransferSyntax>> syntaxes = {
      {"explicit-le", phantom::TransferSyntax::ExplicitLittleEndian},
      {"jpeg-lossless", phantom::TransferSyntax::JpegLossless},
      {"jpeg-ls", phantom::TransferSyntax::JpegLsLossless},
      {"jpeg2000", phantom::TransferSyntax::Jpeg2000Lossless},
      {"rle", phantom::TransferSyntax::RleLossless}};
  phantom::TransferSyntax syntax = phantom::TransferSyntax::ExplicitLittleEndian;
  for (size_t i = 0; i < args.size(); ++i) {
    const bool hasValue = i + 1 < args.size();
    if (args[i] == "--smoke") {
      size = 64, slices = 20, runs = 1;
    } else if (args[i] == "--size" && hasValue) {
      size = std::atoi(args[++i].c_str());
    } else if (args[i] == "--slices" && hasValue) {
      slices = std::atoi(args[++i].c_str());
    } else if (args[i] == "--runs" && hasValue) {
      runs = std::atoi(args[++i].c_str());
    } else if (args[i] == "--dir" && hasValue) {
      dir = args[++i];
    } else if (args[i] == "--syntax" && hasValue) {
      syntaxName = args[++i];
      const auto known = std::find_if(syntaxes.begin(), syntaxes.end(), [&](const auto& s) { return s.first == syntaxName; });
      if (known == syntaxes.end()) {
        std::fprintf(stderr, "error: unknown transfer syntax '%s'\n", syntaxName.c_str());
        return 2;
      }
      syntax = known->second;
    } else {
      std::fprintf(stderr, "error: unknown argument '%s'\n", args[i].c_str());
      return 2;
    }
  }
  if (dir.empty()) {
    const std::string suffix = syntaxName == "explicit-le" ? "" : "-" + syntaxName;
    dir = (fs::temp_directory_path() / ("sightline-bench-load-" + std::to_string(size) + "x" + std::to_string(slices) + suffix)).string();
  }
  writeSeriesIfMissing(dir, size, slices, syntax);
  const std::string self = fs::canonical("/proc/self/exe").string();
  const std::string niftiOut = dir + "-dcm2niix";
  fs::create_directories(niftiOut);

  struct Reader {
    const char* name;
    std::vector<std::string> argv;
  };
  std::vector<Reader> readers = {
      {"cat", {"sh", "-c", "cat '" + dir + "'/* > /dev/null"}},
      {"sightline", {self, "--child-sightline", dir}},
      {"itk-series-reader", {self, "--child-itk", dir}},
  };
  const bool haveDcm2niix = std::system("command -v dcm2niix > /dev/null 2>&1") == 0;
  if (haveDcm2niix) readers.push_back({"dcm2niix", {"dcm2niix", "-o", niftiOut, "-f", "bench", "-w", "1", dir}});

  const double voxelMiB = double(size) * size * slices * 2 / (1024.0 * 1024.0);
  std::printf("series %dx%dx%d int16 (%.1f MiB of voxels, %s) in %s, median of %d warm run(s)\n", size, size,
              slices, voxelMiB, syntaxName.c_str(), dir.c_str(), runs);
  std::printf("%-18s %10s %12s %10s %10s\n", "reader", "wall s", "in-call s", "cpu s", "peak MiB");
  runChild({"sh", "-c", "cat '" + dir + "'/* > /dev/null"});  // warm the page cache
  bool allOk = true;
  for (const Reader& r : readers) {
    std::vector<double> wall, inner, cpu, peak;
    for (int i = 0; i < runs; ++i) {
      const Run run = runChild(r.argv);
      if (!run.ok) std::fprintf(stderr, "error: %s failed (run %d)\n", r.name, i + 1);
      allOk &= run.ok;
      wall.push_back(run.wallSeconds);
      if (run.innerSeconds >= 0) inner.push_back(run.innerSeconds);
      peak.push_back(run.peakMiB);
      cpu.push_back(run.cpuSeconds);
    }
    char innerText[32] = "-";
    if (!inner.empty()) std::snprintf(innerText, sizeof innerText, "%.3f", median(inner));
    std::printf("%-18s %10.3f %12s %10.3f %10.1f\n", r.name, median(wall), innerText, median(cpu), median(peak));
  }
  std::printf("memory target: %.1f MiB (1.2 x voxels + 40 MiB)\n", 1.2 * voxelMiB + 40);
  const Run isolation = runChild({self, "--child-isolation", dir});
  if (!isolation.ok) std::fprintf(stderr, "error: the decoder child measurement failed\n");
  allOk &= isolation.ok;
  std::printf("decoder child, volume loaded: start (fork) %.3f ms, then %.3f ms per file (medians)\n",
              isolation.innerSeconds, isolation.secondValue);
  fs::remove_all(niftiOut);
  return allOk ? 0 : 1;
}
