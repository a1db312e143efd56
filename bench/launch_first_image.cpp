// Launch to the first image (issue 24): the real workstation (`sightline DIR`) started as a
// process on a written CT series, timed from the fork to its log line "sightline: series shown,
// first 3D image" (app/gui/main.cpp: the 3D view has drawn the series at full quality), beside
// the series's load alone (bench_load_child --load: scan and load in a process linking io
// only) in the same round. The app's peak RSS up to that line comes from wait4 after SIGTERM.
// Figures go to docs/performance.md ("Launch to the first image").
//
//   bench_launch [--series ct300|ct1200] [--runs N] [--renderers auto,gpu,cpu] [--root DIR]
//                [--app PATH]...  (another build's sightline, launched beside this build's in
//                                  every round: a baseline measured in the same conditions)
//   bench_launch --smoke          (ctest: 64 x 64 x 20, one run, Auto)
// The series (bench/body_phantom.h, int16 stored with intercept -1024, 0.7 x 0.7 x 1 mm) is
// written once under --root (default $TMPDIR/sightline-bench-launch) by a child process. Every
// launch gets the same HOME under --root with its settings and autosave removed (a first
// start each time; the Mesa shader cache stays, as on a reader's machine), and one unmeasured
// launch first warms it and the page cache. Needs an X display (Xvfb).
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench_args.h"
#include "bench/bench_timing.h"
#include "bench/body_phantom.h"
#include "phantom/dicom_writer.h"

namespace {

using bench::Clock;
using bench::median;
using bench::secondsSince;
namespace fs = std::filesystem;

constexpr const char* kMarker = "sightline: series shown, first 3D image ";

struct Options {
  std::string series = "ct300";
  std::array<int64_t, 3> dims{512, 512, 300};
  int runs = 3;
  std::vector<std::string> renderers{"auto"};
  std::string root = (fs::temp_directory_path() / "sightline-bench-launch").string();
  std::vector<std::string> apps{SIGHTLINE_APP};  // --app: another build's sightline beside this one
};

Options parse(int argc, char** argv) {
  Options o;
  for (bench::Args args(argc, argv); args.next();) {
    if (args.is("--smoke")) {
      o.series = "ct-smoke";
      o.dims = {64, 64, 20};
      o.runs = 1;
      o.root = "bench-launch-smoke";
    } else if (args.is("--series")) {
      o.series = args.value();
      if (o.series == "ct300") o.dims = {512, 512, 300};
      else if (o.series == "ct1200") o.dims = {512, 512, 1200};
      else throw std::runtime_error("unknown series '" + o.series + "' (ct300, ct1200)");
    } else if (args.is("--runs")) {
      o.runs = std::stoi(args.value());
    } else if (args.is("--renderers")) {
      o.renderers.clear();
      std::stringstream in(args.value());
      for (std::string r; std::getline(in, r, ',');) {
        if (r != "auto" && r != "gpu" && r != "cpu") throw std::runtime_error("unknown renderer '" + r + "'");
        o.renderers.push_back(r);
      }
    } else if (args.is("--root")) {
      o.root = args.value();
    } else if (args.is("--app")) {
      o.apps.push_back(fs::canonical(args.value()).string());
    } else {
      args.unknown();
    }
  }
  if (o.runs < 1 || o.renderers.empty()) throw std::runtime_error("--runs needs at least 1 and --renderers a name");
  return o;
}

void writeSeriesIfMissing(const Options& o, const std::string& dir) {
  if (fs::exists(dir) && int64_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())) == o.dims[2]) return;
  fs::remove_all(dir);
  std::fprintf(stderr, "writing %ldx%ldx%ld into %s\n", o.dims[0], o.dims[1], o.dims[2], dir.c_str());
  const pid_t pid = ::fork();  // the writer's memory stays out of this process
  if (pid == 0) {
    phantom::Voxels v;
    v.grid.dims = o.dims;
    v.grid.spacingMm = {0.7, 0.7, 1.0};
    v.int16Voxels.resize(size_t(v.grid.voxelCount()));
    size_t n = 0;
    for (int64_t k = 0; k < o.dims[2]; ++k)
      for (int64_t j = 0; j < o.dims[1]; ++j)
        for (int64_t i = 0; i < o.dims[0]; ++i)
          v.int16Voxels[n++] = int16_t(bench::bodyHuAt(double(i), double(j), double(k), double(o.dims[0]), double(o.dims[1])));
    phantom::SeriesOptions so;
    so.rescaleIntercept = -1024;
    so.signedPixels = true;
    phantom::writeSeries(v, so, dir);
    std::_Exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("writing the series failed");
}

struct Launch {
  double seconds = 0;      // fork to the marker line (or to the end, for the load child)
  double frameSeconds = 0;  // the 3D frame the app reports
  double peakMiB = 0;
  double cpuSeconds = 0;  // user + system of the process and its threads, to the marker
};

// Forks argv with `home` as HOME (settings, autosave) and waits for `marker` on its stderr
// (then SIGTERM) or, without a marker, for its exit; throws when it fails or prints "error:".
Launch launch(const std::vector<std::string>& argv, const std::string& home, const char* marker) {
  int errPipe[2], outPipe[2];
  if (::pipe(errPipe) != 0 || ::pipe(outPipe) != 0) throw std::runtime_error("pipe failed");
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(errPipe[1], STDERR_FILENO);
    ::dup2(outPipe[1], STDOUT_FILENO);
    ::close(errPipe[0]);
    ::close(outPipe[0]);
    ::setenv("HOME", home.c_str(), 1);
    for (const char* v : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME", "XDG_STATE_HOME"}) ::unsetenv(v);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    std::_Exit(127);
  }
  ::close(errPipe[1]);
  ::close(outPipe[1]);
  Launch r;
  std::string err, out;
  bool seen = false;
  pollfd fds[2] = {{errPipe[0], POLLIN, 0}, {outPipe[0], POLLIN, 0}};
  for (int open = 2; open > 0;) {
    if (::poll(fds, 2, 600000) <= 0) {
      ::kill(pid, SIGKILL);
      throw std::runtime_error("no first image within 600 s");
    }
    for (int f = 0; f < 2; ++f) {
      if (fds[f].revents == 0 || fds[f].fd < 0) continue;
      char buf[4096];
      const ssize_t n = ::read(fds[f].fd, buf, sizeof buf);
      if (n <= 0) {
        ::close(fds[f].fd);
        fds[f].fd = -1;
        --open;
        continue;
      }
      (f == 0 ? err : out).append(buf, size_t(n));
    }
    const size_t at = marker ? err.find(marker) : std::string::npos;
    if (!seen && at != std::string::npos && err.find('\n', at) != std::string::npos) {
      r.seconds = secondsSince(t0);
      std::sscanf(err.c_str() + at + std::strlen(marker), "%*f s after start (the frame %lf", &r.frameSeconds);
      seen = true;
      ::kill(pid, SIGTERM);
    }
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  if (!marker) r.seconds = secondsSince(t0);
  r.peakMiB = double(usage.ru_maxrss) / 1024.0;  // KiB on Linux
  r.cpuSeconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                 double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  if (marker && !seen) throw std::runtime_error("the app ended before its first image:\n" + err);
  if (!marker && (!WIFEXITED(status) || WEXITSTATUS(status) != 0)) throw std::runtime_error(argv[0] + " failed:\n" + err);
  if (err.find("error:") != std::string::npos) throw std::runtime_error(argv[0] + " reported:\n" + err);
  return r;
}

void forgetSettings(const std::string& home) {
  fs::remove_all(fs::path(home) / ".config");
  fs::remove_all(fs::path(home) / ".local");
}

int run(const Options& o) {
  const std::string dir = o.root + "/" + o.series, home = o.root + "/home";
  writeSeriesIfMissing(o, dir);
  fs::create_directories(home);
  const double storedMiB = double(o.dims[0] * o.dims[1] * o.dims[2]) * 2 / (1024.0 * 1024.0);
  const std::string self = fs::canonical("/proc/self/exe").string();
  const std::string loadChild = (fs::path(self).parent_path() / "bench_load_child").string();
  auto appArgs = [&](const std::string& app, const std::string& renderer) {
    return std::vector<std::string>{app, dir, "--renderer", renderer};
  };
  // One row per app and renderer; the apps after this build's are named by their number.
  std::vector<std::pair<std::string, std::string>> rows;  // (label, app) per renderer below
  for (size_t a = 0; a < o.apps.size(); ++a) rows.emplace_back(a == 0 ? "" : " app" + std::to_string(a + 1), o.apps[a]);

  forgetSettings(home);
  for (const auto& row : rows) launch(appArgs(row.second, o.renderers.front()), home, kMarker);  // warms the caches
  std::vector<double> load, loadPeak, loadCpu;
  std::map<std::string, std::vector<double>> first, frame, peak, cpu;
  std::vector<std::string> labels;
  for (int round = 0; round < o.runs; ++round) {
    const Launch l = launch({loadChild, "--load", dir}, home, nullptr);
    load.push_back(l.seconds);
    loadPeak.push_back(l.peakMiB);
    loadCpu.push_back(l.cpuSeconds);
    for (const std::string& r : o.renderers) {
      for (const auto& row : rows) {
        const std::string label = r + row.first;
        if (round == 0) labels.push_back(label);
        forgetSettings(home);
        const Launch a = launch(appArgs(row.second, r), home, kMarker);
        first[label].push_back(a.seconds);
        frame[label].push_back(a.frameSeconds);
        peak[label].push_back(a.peakMiB);
        cpu[label].push_back(a.cpuSeconds);
        std::fprintf(stderr, "round %d: load %.3f s, %s: first image %.3f s (CPU %.3f s), peak %.1f MiB\n", round + 1,
                     l.seconds, label.c_str(), a.seconds, a.cpuSeconds, a.peakMiB);
      }
    }
  }
  std::printf("series %s (%ldx%ldx%ld int16, %.1f MiB stored), %d run(s), medians\n", o.series.c_str(), o.dims[0],
              o.dims[1], o.dims[2], storedMiB, o.runs);
  for (size_t a = 1; a < o.apps.size(); ++a) std::printf("app%zu: %s\n", a + 1, o.apps[a].c_str());
  std::printf("load alone (bench_load_child --load, process start to loaded): %.3f s (CPU %.3f s), peak %.1f MiB\n",
              median(load), median(loadCpu), median(loadPeak));
  std::printf("%-13s %14s %10s %10s %12s %10s %14s\n", "renderer", "first image s", "- load s", "CPU s", "3D frame s",
              "peak MiB", "peak / stored");
  for (const std::string& label : labels)
    std::printf("%-13s %14.3f %10.3f %10.3f %12.3f %10.1f %14.2f\n", label.c_str(), median(first[label]),
                median(first[label]) - median(load), median(cpu[label]), median(frame[label]), median(peak[label]),
                median(peak[label]) / storedMiB);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
