// Loading benchmark: generated DICOM series in the layouts scanners write, warm cache, read
// by Sightline's loader, `cat`, dcm2niix and (--with-itk) a plain ITK ImageSeriesReader +
// GDCMImageIO, beside a "memory floor": a process that only obtains and writes a buffer of the
// stored size, which every reader that holds the volume pays and `cat` does not. Runs are
// interleaved: each round runs every reader once, so the page cache and free memory are
// churned between two loads of one reader (dcm2niix writes its NIfTI), as on a workstation
// that opens a study after other work. The rounds' orders are balanced (roundOrders): over
// a full set of rounds every reader runs right after every other one equally often, so no
// reader always follows the one that churns memory most. Each reader runs in its own process
// so its peak RSS is its own (wait4); medians of the rounds are reported, with the CPU time
// (user + system, all threads) and for the in-process readers the time in the load call itself.
// Figures go to docs/performance.md ("Loading").
//
//   bench_load [--series NAME,...] [--runs N] [--root DIR] [--syntax S] [--with-itk]
//              (--runs: rounds; default one balanced set, 4 rounds for the four readers)
//   bench_load --smoke                 (ctest: the small layouts, 1 round)
// Series (written once under --root, default $TMPDIR/sightline-bench-load, never committed):
//   ct300   512x512x300  signed 16-bit, RescaleIntercept -1024 (GE-style CT)
//   ct1200  512x512x1200 the same layout
//   mr200   384x384x200  unsigned 12-bit, RescaleSlope 2.36 (Philips-style MR)
//   ct2000  512x512x2000 the CT layout, 1 GiB stored
// Default: all four. --syntax: explicit-le (default), jpeg-lossless, jpeg-ls, jpeg2000 or rle.
// Compressed files are decoded in child processes (io/isolated_decode.h); the cost of one
// such child is measured on its own as well ("decoder child" line, --isolation).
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

#include "bench/bench_timing.h"
#include "io/series.h"
#include "phantom/dicom_writer.h"

namespace {

using bench::Clock;
using bench::secondsSince;
using bench::median;

namespace fs = std::filesystem;
// Child mode (ITK's reader, linked only here): load the series and print the in-process
// seconds on stdout. Sightline's reader runs in bench_load_child (load_child.cpp), which links
// only io, as `sightline-cli info` does, so its start-up is the product's, not this program's.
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


// Reader orders for the rounds, a Williams design: the first order is 0, 1, n-1, 2, n-2, ...,
// the others add 1, 2, ... (mod n), and for odd n their reverses follow. Within these orders
// every reader comes right after every other one equally often (once for even n, twice for
// odd n), so a full set is n orders for even n and 2n for odd n.
std::vector<std::vector<size_t>> roundOrders(size_t n) {
  std::vector<size_t> first{0};
  for (size_t lo = 1, hi = n - 1; first.size() < n;) first.push_back(first.size() % 2 ? lo++ : hi--);
  std::vector<std::vector<size_t>> orders;
  for (size_t shift = 0; shift < n; ++shift) {
    std::vector<size_t> order;
    for (size_t k : first) order.push_back((k + shift) % n);
    orders.push_back(order);
  }
  if (n % 2 == 1)
    for (size_t i = 0; i < n; ++i) orders.emplace_back(orders[i].rbegin(), orders[i].rend());
  return orders;
}

// One series layout as a scanner writes it.
struct Layout {
  std::string name;
  int columns, rows, slices;
  bool signedPixels;
  int bitsStored;
  double slope, intercept;
  const char* what;
};

const std::vector<Layout>& layouts() {
  static const std::vector<Layout> all = {
      {"ct300", 512, 512, 300, true, 16, 1, -1024, "signed 16-bit, intercept -1024 (GE-style CT)"},
      {"ct1200", 512, 512, 1200, true, 16, 1, -1024, "signed 16-bit, intercept -1024 (GE-style CT)"},
      {"mr200", 384, 384, 200, false, 12, 2.36, 0, "unsigned 12-bit, slope 2.36 (Philips-style MR)"},
      {"ct2000", 512, 512, 2000, true, 16, 1, -1024, "signed 16-bit, intercept -1024 (GE-style CT)"},
      {"ct-smoke", 64, 64, 20, true, 16, 1, -1024, "signed 16-bit, intercept -1024"},
      {"mr-smoke", 48, 48, 12, false, 12, 2.36, 0, "unsigned 12-bit, slope 2.36"},
  };
  return all;
}

double storedMiB(const Layout& l) { return double(l.columns) * l.rows * l.slices * 2 / (1024.0 * 1024.0); }

// Stored values cycle through most of the layout's range, so no loader can shortcut them.
void writeSeriesIfMissing(const Layout& l, const std::string& dir, phantom::TransferSyntax syntax) {
  if (fs::exists(dir) && size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator())) == size_t(l.slices)) return;
  fs::remove_all(dir);
  std::fprintf(stderr, "writing %s (%dx%dx%d) into %s\n", l.name.c_str(), l.columns, l.rows, l.slices, dir.c_str());
  phantom::Voxels v;
  v.grid.dims = {l.columns, l.rows, l.slices};
  v.grid.spacingMm = {0.7, 0.7, 1.0};
  const size_t count = size_t(v.grid.voxelCount());
  const int levels = l.signedPixels ? 4001 : (1 << l.bitsStored);
  auto stored = [&](size_t n) { return int(n % size_t(levels)); };
  if (l.slope == 1) {
    v.int16Voxels.resize(count);
    for (size_t n = 0; n < count; ++n) v.int16Voxels[n] = int16_t(stored(n) + int(l.intercept));
  } else {
    v.type = core::VoxelType::Float32;
    v.floatVoxels.resize(count);
    for (size_t n = 0; n < count; ++n) v.floatVoxels[n] = float(stored(n) * l.slope + l.intercept);
  }
  phantom::SeriesOptions o;
  o.modality = l.slope == 1 ? phantom::Modality::CT : phantom::Modality::MR;
  o.rescaleSlope = l.slope;
  o.rescaleIntercept = l.intercept;
  o.signedPixels = l.signedPixels;
  o.bitsStored = l.bitsStored;
  o.transferSyntax = syntax;
  phantom::writeSeries(v, o, dir);
}

struct Reader {
  std::string name;
  std::vector<std::string> argv;
  std::vector<double> wall, inner, cpu, peak;
};

void report(const Layout& l, const std::vector<Reader>& readers) {
  std::printf("\n%s: %dx%dx%d, %s, %.1f MiB stored, %zu interleaved round(s)\n", l.name.c_str(), l.columns, l.rows,
              l.slices, l.what, storedMiB(l), readers.front().wall.size());
  std::printf("%-18s %10s %12s %10s %10s\n", "reader", "wall s", "in-call s", "cpu s", "peak MiB");
  for (const Reader& r : readers) {
    char innerText[32] = "-";
    if (!r.inner.empty()) std::snprintf(innerText, sizeof innerText, "%.3f", median(r.inner));
    std::printf("%-18s %10.3f %12s %10.3f %10.1f\n", r.name.c_str(), median(r.wall), innerText, median(r.cpu), median(r.peak));
  }
  auto wallOf = [&](const std::string& name) {
    for (const Reader& r : readers)
      if (r.name == name) return median(r.wall);
    return 0.0;
  };
  const double ours = wallOf("sightline"), cat = wallOf("cat"), dcm2niix = wallOf("dcm2niix");
  std::fflush(stdout);
  std::printf("sightline wall vs cat %.2fx (target <= 1.0)", cat > 0 ? ours / cat : 0);
  if (dcm2niix > 0) std::printf(", vs dcm2niix %.2fx (target <= 0.6)", ours / dcm2niix);
  std::printf("; memory target %.1f MiB (1.1 x stored + 40)\n", 1.1 * storedMiB(l) + 40);
  const double floor = wallOf("memory floor");
  if (floor > 0 && cat > 0)
    std::printf("memory floor (fresh buffer of the stored size written once, no file read) %.2fx cat; sightline - floor %.3f s\n",
                floor / cat, ours - floor);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--child-itk") return loadWithItk(args[1]);
  int runs = 0;  // 0: one balanced set of rounds (roundOrders)
  bool withItk = false, isolation = false;
  std::string root = (fs::temp_directory_path() / "sightline-bench-load").string(), syntaxName = "explicit-le";
  std::vector<std::string> names = {"ct300", "ct1200", "mr200", "ct2000"};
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
      names = {"ct-smoke", "mr-smoke"}, runs = 1, isolation = true;
    } else if (args[i] == "--series" && hasValue) {
      names.clear();
      std::string list = args[++i];
      for (size_t at = 0; at <= list.size();) {
        const size_t comma = std::min(list.find(',', at), list.size());
        names.push_back(list.substr(at, comma - at));
        at = comma + 1;
      }
    } else if (args[i] == "--runs" && hasValue) {
      runs = std::max(1, std::atoi(args[++i].c_str()));
    } else if (args[i] == "--root" && hasValue) {
      root = args[++i];
    } else if (args[i] == "--with-itk") {
      withItk = true;
    } else if (args[i] == "--isolation") {
      isolation = true;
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
  std::vector<Layout> chosen;
  for (const std::string& n : names) {
    const auto it = std::find_if(layouts().begin(), layouts().end(), [&](const Layout& l) { return l.name == n; });
    if (it == layouts().end()) {
      std::fprintf(stderr, "error: unknown series '%s' (ct300, ct1200, mr200, ct2000)\n", n.c_str());
      return 2;
    }
    chosen.push_back(*it);
  }
  const std::string self = fs::canonical("/proc/self/exe").string();
  const std::string child = (fs::path(self).parent_path() / "bench_load_child").string();
  const bool haveDcm2niix = std::system("command -v dcm2niix > /dev/null 2>&1") == 0;
  const std::string suffix = syntaxName == "explicit-le" ? "" : "-" + syntaxName;
  std::printf("transfer syntax %s, series under %s\n", syntaxName.c_str(), root.c_str());
  bool allOk = true;
  for (const Layout& l : chosen) {
    const std::string dir = root + "/" + l.name + suffix, niftiOut = dir + "-dcm2niix";
    writeSeriesIfMissing(l, dir, syntax);
    fs::create_directories(niftiOut);
    std::vector<Reader> readers = {{"sightline", {child, "--load", dir}, {}, {}, {}, {}},
                                   {"cat", {"sh", "-c", "cat '" + dir + "'/* > /dev/null"}, {}, {}, {}, {}}};
    const size_t storedBytes = size_t(l.columns) * size_t(l.rows) * size_t(l.slices) * 2;
    readers.push_back({"memory floor", {child, "--fill", std::to_string(storedBytes)}, {}, {}, {}, {}});
    if (haveDcm2niix) readers.push_back({"dcm2niix", {"dcm2niix", "-o", niftiOut, "-f", "bench", "-w", "1", dir}, {}, {}, {}, {}});
    if (withItk) readers.push_back({"itk-series-reader", {self, "--child-itk", dir}, {}, {}, {}, {}});
    runChild({"sh", "-c", "cat '" + dir + "'/* > /dev/null"});  // warm the page cache
    const auto orders = roundOrders(readers.size());
    const int rounds = runs > 0 ? runs : int(orders.size());
    if (rounds > 1 && size_t(rounds) % orders.size() != 0)
      std::fprintf(stderr, "note: %d rounds are not a whole number of balanced sets (%zu rounds each)\n", rounds, orders.size());
    for (int round = 0; round < rounds; ++round) {
      for (size_t step : orders[size_t(round) % orders.size()]) {
        Reader& r = readers[step];
        const Run run = runChild(r.argv);
        if (!run.ok) std::fprintf(stderr, "error: %s failed on %s (round %d)\n", r.name.c_str(), l.name.c_str(), round + 1);
        allOk &= run.ok;
        r.wall.push_back(run.wallSeconds);
        if (run.innerSeconds >= 0) r.inner.push_back(run.innerSeconds);
        r.peak.push_back(run.peakMiB);
        r.cpu.push_back(run.cpuSeconds);
      }
    }
    report(l, readers);
    if (isolation) {
      const Run cost = runChild({child, "--isolation", dir});
      if (!cost.ok) std::fprintf(stderr, "error: the decoder child measurement failed\n");
      allOk &= cost.ok;
      std::printf("decoder child, volume loaded: start (fork) %.3f ms, then %.3f ms per file (medians)\n",
                  cost.innerSeconds, cost.secondValue);
    }
    fs::remove_all(niftiOut);
  }
  return allOk ? 0 : 1;
}
