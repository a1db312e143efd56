// PACS retrieve benchmark: a 300-image 512x512 CT series (150 MiB, phantom generator) on a
// local Orthanc (tests/pacs/orthanc_server.h: its own folder and ports), retrieved over
// DICOMweb (WADO-RS) and DIMSE (C-GET) by `sightline-cli pacs get`, beside DCMTK's getscu
// and curl (WADO-RS, the multipart body saved as one file), each a fresh process into an
// empty folder; median wall time of several runs, in the same invocation, as images per
// second. sightline-cli's figures include its start (the dispatcher, then the sightline-pacs
// it execs: DCMTK and Qt; each timed alone as `--version` beside `getscu --version`), so
// pacs::Client's retrieve is also timed inside this process, from connecting to the last
// file renamed into place.
// Figures go to docs/performance.md ("PACS retrieve").
//
//   bench_pacs_retrieve [--size N] [--slices N] [--runs N]   (defaults 512 300 3)
//   bench_pacs_retrieve --smoke                               (ctest: 64x64x10, 1 run)
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/bench_timing.h"
#include "pacs/client.h"
#include "phantom/dicom_writer.h"
#include "tests/pacs/orthanc_server.h"

namespace {

using bench::Clock;
using bench::median;

namespace fs = std::filesystem;
using pacstest::OrthancServer;

// CPU seconds (user + system) a child used, from wait4, or this process so far.
double cpuSeconds(const rusage& u) {
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}
double ownCpuSeconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return cpuSeconds(u);
}

// Runs argv (no shell) with extra environment entries; returns its wall seconds, or -1
// when it failed, and its CPU seconds in *cpu: on a machine shared with other work the
// wall time swings with the load, the client's own CPU time much less.
double timed(const std::vector<std::string>& argv, const std::vector<std::string>& env, double* cpu = nullptr) {
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  if (cpu) *cpu = cpuSeconds(usage);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? s : -1;
}

int filesIn(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  int size = 512, slices = 300, runs = 3;
  bool smoke = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--smoke") smoke = true;
    else if (a == "--size" && i + 1 < argc) size = std::atoi(argv[++i]);
    else if (a == "--slices" && i + 1 < argc) slices = std::atoi(argv[++i]);
    else if (a == "--runs" && i + 1 < argc) runs = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "error: unknown option '%s'\n", a.c_str());
      return 2;
    }
  }
  if (smoke) size = 64, slices = 10, runs = 1;
  if (const std::string why = OrthancServer::missingReason(); !why.empty()) {
    std::fprintf(stderr, "error: %s\n", why.c_str());
    return 1;
  }
  QCoreApplication app(argc, argv);
  const fs::path work = fs::temp_directory_path() / ("sightline-bench-pacs-" + std::to_string(::getpid()));
  try {
    // The series: CT-like values in a 512x512 grid, one file per slice.
    phantom::Voxels v;
    v.grid.dims = {size, size, slices};
    v.grid.spacingMm = {0.7, 0.7, 1.0};
    v.int16Voxels.resize(size_t(v.grid.voxelCount()));
    for (size_t n = 0; n < v.int16Voxels.size(); ++n) v.int16Voxels[n] = int16_t(int(n * 2654435761u % 2400) - 1000);
    const phantom::SeriesTruth truth = phantom::writeSeries(v, {}, (work / "source").string());
    std::vector<std::string> files;
    for (const auto& f : truth.files) files.push_back(f.path);

    OrthancServer server((work / "orthanc").string());
    server.upload(files);
    const std::string servers = server.writeServersFile((work / "servers.json").string());
    const std::string port = std::to_string(server.dicomPort());
    const std::string url = server.dicomWebUrl() + "/studies/" + truth.studyUid + "/series/" + truth.seriesUid;
    // curl reads the credentials from a file, not from its command line.
    const std::string curlConfig = (work / "curl.cfg").string();
    std::ofstream(curlConfig) << "user = \"" << OrthancServer::kUser << ":" << OrthancServer::kPassword << "\"\n";
    const std::string password = std::string(OrthancServer::kPasswordEnv) + "=" + OrthancServer::kPassword;

    struct Row {
      std::string name;
      std::vector<std::string> args;
      std::vector<std::string> env;
      bool oneFile;  // curl saves the whole multipart body
    };
    auto out = [&](const std::string& tool, int run) { return (work / ("out-" + tool + "-" + std::to_string(run))).string(); };
    const std::string cli = SIGHTLINE_CLI;
    std::vector<Row> rows = {
        {"sightline-cli pacs get (DICOMweb)", {cli, "pacs", "get", "--servers", servers, "--server", "web", "--series", truth.seriesUid, "--out"}, {password}, false},
        {"curl WADO-RS (one multipart file)", {"curl", "-sf", "-K", curlConfig, "-H", "Accept: multipart/related; type=\"application/dicom\"; transfer-syntax=*", url, "-o"}, {}, true},
        {"sightline-cli pacs get (DIMSE C-GET)", {cli, "pacs", "get", "--servers", servers, "--server", "dimse", "--series", truth.seriesUid, "--out"}, {}, false},
        {"getscu (DCMTK), TCP_NODELAY=1", {"getscu", "-S", "-aet", OrthancServer::kCallingAet, "-aec", OrthancServer::kAet, "-k", "QueryRetrieveLevel=SERIES", "-k", "StudyInstanceUID=" + truth.studyUid, "-k", "SeriesInstanceUID=" + truth.seriesUid, "127.0.0.1", port, "-od"}, {"TCP_NODELAY=1"}, false},
    };
    // In-process: pacs::Client's retrieve alone, DICOMweb then DIMSE.
    pacs::Server web, dimse;
    web.name = "web";
    web.dicomweb = server.dicomWebUrl();
    web.user = OrthancServer::kUser;
    dimse.name = "dimse";
    dimse.dimse = pacs::DimseEndpoint{"127.0.0.1", server.dicomPort(), OrthancServer::kAet, OrthancServer::kCallingAet};
    std::vector<std::vector<double>> seconds(rows.size());
    std::vector<std::vector<double>> inProcess(2), cpuSecondsOf(rows.size()), inProcessCpu(2);
    // One run: every row, then both in-process retrieves, so all share the machine's and the
    // server's state (its storage cache) alike.
    for (int run = 0; run < runs; ++run) {
      for (size_t r = 0; r < rows.size(); ++r) {  // interleaved, so the rows share the machine's state
        const std::string dir = out(std::to_string(r), run);
        fs::create_directories(dir);
        std::vector<std::string> args = rows[r].args;
        args.push_back(rows[r].oneFile ? dir + "/series.multipart" : dir);
        double cpu = 0;
        const double s = timed(args, rows[r].env, &cpu);
        const int n = filesIn(dir);
        if (s < 0 || (!rows[r].oneFile && n != slices)) {
          std::fprintf(stderr, "error: %s failed (%d of %d files)\n", rows[r].name.c_str(), n, slices);
          fs::remove_all(work);
          return 1;
        }
        seconds[r].push_back(s);
        cpuSecondsOf[r].push_back(cpu);
        fs::remove_all(dir);
      }
      for (int p = 0; p < 2; ++p) {
        const std::string dir = out("in-process-" + std::to_string(p), run);
        const auto t0 = Clock::now();
        const double cpu0 = ownCpuSeconds();
        pacs::RetrieveFolder folder(dir);
        const auto outcome = pacs::makeClient(p == 0 ? web : dimse, OrthancServer::kPassword)
                                 ->retrieve(truth.studyUid, truth.seriesUid, folder, {});
        inProcess[size_t(p)].push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        inProcessCpu[size_t(p)].push_back(ownCpuSeconds() - cpu0);
        if (outcome.received != slices) throw std::runtime_error("an in-process retrieve came back incomplete");
        fs::remove_all(dir);
      }
    }
    // Start-up alone (no network): what the CLI rows carry beyond the transfer.
    // Wall and CPU seconds of the dispatcher, the pacs program it execs, and getscu.
    const std::vector<std::string> startNames{"sightline-cli", "sightline-pacs", "getscu"};
    const std::vector<std::string> startPrograms{cli, SIGHTLINE_PACS_PROGRAM, "getscu"};
    std::vector<std::vector<double>> startWall(3), startCpu(3);
    for (int run = 0; run < runs; ++run) {
      for (size_t p = 0; p < startPrograms.size(); ++p) {
        double c = 0;
        startWall[p].push_back(timed({startPrograms[p], "--version"}, {}, &c));
        startCpu[p].push_back(c);
      }
    }
    const double mib = double(v.int16Voxels.size()) * 2 / (1 << 20);
    std::printf("series: %dx%dx%d int16, %.1f MiB of voxels, %d runs (medians)\n\n", size, size, slices, mib, runs);
    std::printf("| retrieve | wall s (min-max) | images/s | vs its peer | client CPU s | CPU vs its peer |\n"
                "| --- | --- | --- | --- | --- | --- |\n");
    for (size_t r = 0; r < rows.size(); ++r) {
      const double s = median(seconds[r]), peer = median(seconds[r ^ 1]);
      const double c = median(cpuSecondsOf[r]), cpeer = median(cpuSecondsOf[r ^ 1]);
      std::printf("| %s | %.3f (%.2f-%.2f) | %.0f | %.2fx | %.3f | %.2fx |\n", rows[r].name.c_str(), s,
                  *std::min_element(seconds[r].begin(), seconds[r].end()), *std::max_element(seconds[r].begin(), seconds[r].end()),
                  slices / s, peer / s, c, cpeer / c);
    }
    for (int p = 0; p < 2; ++p) {
      const auto& w = inProcess[size_t(p)];
      const double s = median(w), c = median(inProcessCpu[size_t(p)]);
      const size_t peer = p == 0 ? 1 : 3;
      std::printf("| pacs::Client in-process (%s) | %.3f (%.2f-%.2f) | %.0f | %.2fx vs %s | %.3f | %.2fx |\n",
                  p == 0 ? "DICOMweb" : "DIMSE", s, *std::min_element(w.begin(), w.end()), *std::max_element(w.begin(), w.end()),
                  slices / s, median(seconds[peer]) / s, p == 0 ? "curl" : "getscu", c, median(cpuSecondsOf[peer]) / c);
    }
    std::printf("\nstart-up alone (--version, no network), wall s / CPU ms:");
    for (size_t p = 0; p < startNames.size(); ++p)
      std::printf(" %s %.3f / %.1f%s", startNames[p].c_str(), median(startWall[p]), 1e3 * median(startCpu[p]),
                  p + 1 < startNames.size() ? "," : "\n");
    server.stop();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    fs::remove_all(work);
    return 1;
  }
  fs::remove_all(work);
  return 0;
}
