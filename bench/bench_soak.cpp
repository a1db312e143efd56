// Soak (issue 25, "Soak"; docs/reliability.md, "Soak"): the real workstation (ui::MainWindow,
// in-process, under an X display) for a bounded time, as a long reading session uses it.
// N studies (phantom DICOM series of N different patients, written here into a temporary
// folder) are opened in turn, each replacing the last; in each a ruler is placed
// (MeasureTool::placePoint) and undone (Edit > Undo's action); every few studies the window is
// destroyed and a new one made. Between studies, M retrieves in all are started and cancelled
// (or let complete) through ui::PacsWorker against a real Orthanc started on loopback
// (tests/pacs/orthanc_server.h), DICOMweb and DIMSE alternately, as pacs_cancel_stress does.
//
//   bench_soak [--studies N] [--retrieves M] [--recreate-every K] [--max-seconds S] [--seed S] [--trim] [--no-fork] [--json]
//   (defaults: 30 studies, 100 retrieves, a new window every 5 studies, 600 s, seed 20261222)
//
// The work runs in a child process; the parent reports a crash (signal) as a figure instead
// of dying with it. Reports: crashes, studies and retrieves done, RSS after the 5th study and
// at the end (growth in percent; target under 5%; and over the second half of the studies), open file descriptors (/proc/self/fd) and
// threads (/proc/self/task) at the start (after the first study is open: Qt, VTK, the loader's
// threads are up) and at the end (same state: one window, one study open), wall time. Stops
// after --max-seconds and reports what it did. A benchmark: it asserts nothing.
#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <malloc.h>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_args.h"
#include "phantom/dicom_writer.h"
#include "phantom/voxelize.h"
#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "ui/document/document_library.h"
#include "ui/main_window.h"
#include "ui/measure/measure_tool.h"
#include "ui/pacs/pacs_cache.h"
#include "ui/pacs/pacs_worker.h"
#include "ui/views/mpr_view.h"

namespace fs = std::filesystem;
using pacstest::OrthancServer;

namespace {

struct Options {
  int studies = 30, retrieves = 100, recreateEvery = 5;
  double maxSeconds = 600;
  unsigned seed = 20261222;
  bool json = false;
  bool trim = false;  // malloc_trim(0) before every RSS sample: freed heap returned, what stays is live
  bool noFork = false;  // the work in this process (heaptrack, a debugger); a crash is then the bench's
};

bool gTrim = false;

double residentMiB() {
  if (gTrim) ::malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

int entries(const char* dir) {
  int n = 0;
  if (DIR* d = ::opendir(dir)) {
    while (const dirent* e = ::readdir(d))
      if (e->d_name[0] != '.') ++n;
    ::closedir(d);
  }
  return n;
}
int openFds() { return entries("/proc/self/fd") - 1; }  // less the descriptor opendir holds
int threads() { return entries("/proc/self/task"); }

bool waitFor(const std::function<bool()>& condition, int timeoutMs) {
  QElapsedTimer elapsed;
  elapsed.start();
  QTimer poll;
  poll.start(5);
  while (!condition()) {
    if (elapsed.elapsed() > timeoutMs) return false;
    QApplication::processEvents(QEventLoop::WaitForMoreEvents);
    QApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  }
  return true;
}

// A sphere of its own radius and value per patient, so every study differs.
std::string writeStudy(const std::string& root, int i) {
  core::Grid grid;
  grid.dims = {64, 56, 48};
  grid.spacingMm = {1.5, 1.5, 2.0};
  grid.originLps = {-47, -41, -47};
  phantom::Phantom p;
  p.backgroundValue = -1000;
  p.add(phantom::Sphere{{0, 0, 0}, 18.0 + (i % 7)}, 300 + 10 * i, "sphere");
  phantom::SeriesOptions o;
  o.patientName = "SOAK^PATIENT" + std::to_string(i);
  o.patientId = "SOAK-" + std::to_string(1000 + i);
  o.studyUid = "1.2.826.0.1.3680043.9.7781.25." + std::to_string(i + 1);
  o.seriesUid = o.studyUid + ".1";
  o.frameOfReferenceUid = o.studyUid + ".2";
  o.seriesDescription = "Soak study " + std::to_string(i);
  const std::string dir = root + "/study" + std::to_string(i);
  phantom::writeSeries(phantom::voxelize(p, grid), o, dir);
  return dir;
}

struct Report {
  int studiesDone = 0, studiesFailed = 0, windowsMade = 0, measurementsPlaced = 0, measurementsUndone = 0;
  int retrievesDone = 0, retrievesCancelled = 0, retrievesCompleted = 0, retrievesFailed = 0;
  int completedWeb = 0, completedDimse = 0, completedDespiteCancel = 0, workersDestroyed = 0;
  std::vector<double> rssPerStudyMiB;
  double rssAfter5thMiB = 0, rssEndMiB = 0, rssStartMiB = 0, rssPeakMiB = 0;
  int fdsStart = -1, fdsEnd = -1, threadsStart = -1, threadsEnd = -1;
  int fdsProcessStart = -1, threadsProcessStart = -1;
  double wallS = 0;
  bool stoppedAtLimit = false;
  std::string orthanc = "started";
  std::string firstFailure;
};

class Soak {
 public:
  Soak(const Options& o, Report& r) : o_(o), r_(r), random_(o.seed) {}

  int run() {
    const auto started = std::chrono::steady_clock::now();
    auto elapsedS = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
    QTemporaryDir dir;
    std::vector<std::string> studies;
    for (int i = 0; i < o_.studies; ++i) studies.push_back(writeStudy(dir.path().toStdString(), i));

    if (o_.retrieves > 0) startOrthanc(dir.path().toStdString());

    int retrievesPlanned = 0;
    for (int i = 0; i < o_.studies; ++i) {
      if (elapsedS() > o_.maxSeconds) {
        r_.stoppedAtLimit = true;
        break;
      }
      if (!window_ || (i > 0 && i % o_.recreateEvery == 0)) newWindow();
      openStudy(studies[size_t(i)]);
      measureAndUndo();
      if (i == 0) {  // the start: one window, one study open, every lazy part made
        r_.fdsStart = openFds();
        r_.threadsStart = threads();
        r_.rssStartMiB = residentMiB();
      }
      // This study's share of the retrieves, spread over the session.
      const int until = server_ ? int((long(i) + 1) * o_.retrieves / o_.studies) : 0;
      for (; retrievesPlanned < until; ++retrievesPlanned) {
        if (elapsedS() > o_.maxSeconds) {
          r_.stoppedAtLimit = true;
          break;
        }
        retrieveAndCancel(retrievesPlanned);
      }
      r_.rssPeakMiB = std::max(r_.rssPeakMiB, residentMiB());
      if (i == 4) r_.rssAfter5thMiB = residentMiB();
      r_.rssPerStudyMiB.push_back(residentMiB());
      if (std::getenv("BENCH_SOAK_MALLINFO")) {  // glibc's counters: heap, in use, free, large blocks in own mappings
        const struct mallinfo2 m = ::mallinfo2();
        std::fprintf(stderr, "study %d rss %.1f arena %.1f inuse %.1f free %.1f mmap %.1f keep %.1f\n", i + 1, residentMiB(),
                     m.arena / 1048576.0, m.uordblks / 1048576.0, m.fordblks / 1048576.0, m.hblkhd / 1048576.0, m.keepcost / 1048576.0);
      }
      // A heap profile's cut (heaptrack --no-fork): what is allocated and not freed after study k.
      if (const char* exitAfter = std::getenv("BENCH_SOAK_EXIT_AFTER"); exitAfter && std::atoi(exitAfter) == i + 1) ::_exit(0);
      if (const char* smaps = std::getenv("BENCH_SOAK_SMAPS_DIR")) {  // where the resident memory lies, per study
        std::ifstream in("/proc/self/smaps");
        std::ofstream(std::string(smaps) + "/study-" + std::to_string(i + 1) + ".smaps") << in.rdbuf();
      }
      if (r_.stoppedAtLimit) break;
    }
    worker_.reset();
    QApplication::processEvents();
    QApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    r_.rssEndMiB = residentMiB();
    r_.fdsEnd = openFds();
    r_.threadsEnd = threads();
    window_.reset();
    if (server_) server_->stop();
    r_.wallS = elapsedS();
    return 0;
  }

 private:
  void fail(const std::string& what) {
    if (r_.firstFailure.empty()) r_.firstFailure = what;
  }

  void newWindow() {
    window_.reset();
    QApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    window_ = std::make_unique<ui::MainWindow>();
    window_->resize(800, 600);  // small panes: software rendering under Xvfb is the cost
    window_->show();
    QApplication::processEvents();
    ++r_.windowsMade;
  }

  void openStudy(const std::string& folder) {
    bool opened = false, failed = false;
    QObject scope;
    QObject::connect(window_.get(), &ui::MainWindow::seriesOpened, &scope, [&] { opened = true; });
    QObject::connect(window_.get(), &ui::MainWindow::loadFailed, &scope, [&](const QString& m, const QString&) {
      failed = true;
      fail("open " + folder + ": " + m.toStdString());
    });
    window_->openFolder(QString::fromStdString(folder));
    if (!waitFor([&] { return (opened || failed) && !window_->loading(); }, 60000)) fail("open " + folder + ": timed out");
    for (QMessageBox* box : window_->findChildren<QMessageBox*>())
      if (box->isVisible()) box->close();
    window_->renderAll();
    QApplication::processEvents();
    if (opened) ++r_.studiesDone; else ++r_.studiesFailed;
  }

  // A ruler on the axial slice through the pane's centre, then Edit > Undo.
  void measureAndUndo() {
    ui::MeasureTool& tool = *window_->measureTool();
    ui::MprView& axial = *window_->mprView(render::PatientPlane::Axial);
    const QPoint c(axial.vtkWidget()->width() / 2, axial.vtkWidget()->height() / 2);
    const int before = tool.count();
    tool.setKind(ui::MeasureTool::Kind::Ruler);
    tool.placePoint(axial.widgetToLps(c - QPoint(20, 10)));
    tool.placePoint(axial.widgetToLps(c + QPoint(25, 15)));
    tool.setKind(ui::MeasureTool::Kind::None);
    QApplication::processEvents();
    if (tool.count() != before + 1) fail("the ruler was not placed");
    else ++r_.measurementsPlaced;
    window_->documents()->undoAction()->trigger();
    QApplication::processEvents();
    if (tool.count() != before) fail("undo did not remove the ruler");
    else ++r_.measurementsUndone;
  }

  void startOrthanc(const std::string& root) {
    if (const std::string why = OrthancServer::missingReason(); !why.empty()) {
      r_.orthanc = "missing: " + why;
      return;
    }
    try {
      series_ = pacstest::phantomSeries("soak-64x64x40", {64, 64, 40}, {});
      server_ = std::make_unique<OrthancServer>(root + "/orthanc", pacstest::seededStorage("soak", {series_}));
    } catch (const std::exception& e) {
      r_.orthanc = std::string("failed: ") + e.what();
      server_.reset();
    }
  }

  pacs::Server server(bool web) const {
    pacs::Server s;
    s.name = web ? "web" : "dimse";
    if (web) {
      s.dicomweb = server_->dicomWebUrl();
      s.user = OrthancServer::kUser;
    } else {
      s.dimse = pacs::DimseEndpoint{"127.0.0.1", server_->dicomPort(), OrthancServer::kAet, OrthancServer::kCallingAet};
    }
    return s;
  }

  // One retrieve of the 40-image series, cancelled at a seeded image (1-30), at once, or let
  // complete (1 in 8), or ended by destroying the worker (1 in 8), as the dialog's owner does.
  void retrieveAndCancel(int round) {
    const bool web = round % 2 == 0;
    const int kind = std::uniform_int_distribution<int>(0, 7)(random_);
    const int at = std::uniform_int_distribution<int>(1, 30)(random_);
    const bool atOnce = kind == 0, complete = kind == 1, destroy = kind == 2;
    if (!worker_) worker_ = std::make_unique<ui::PacsWorker>();
    worker_->setTimeout(30);
    int outcome = 0;  // 1 cancelled, 2 retrieved, 3 failed: the first one seen counts
    bool destroyed = false;
    QObject scope;
    QObject::connect(worker_.get(), &ui::PacsWorker::progress, &scope, [&](int received, int) {
      if (complete || destroyed || received < at) return;
      if (destroy) {
        destroyed = true;
        worker_.reset();  // cancels and waits for the job
      } else {
        worker_->cancel();
      }
    });
    QObject::connect(worker_.get(), &ui::PacsWorker::cancelled, &scope, [&](int) {
      if (!outcome) outcome = 1;
    });
    QObject::connect(worker_.get(), &ui::PacsWorker::retrieved, &scope, [&](int, int) {
      if (!outcome) outcome = 2;
    });
    QObject::connect(worker_.get(), &ui::PacsWorker::failed, &scope, [&](const QString& m) {
      if (!outcome) outcome = 3;
      fail("retrieve " + std::to_string(round) + ": " + m.toStdString());
    });
    QTemporaryDir cache;
    const std::vector<ui::PacsWorker::Item> items{{QString::fromStdString(series_.studyUid), QString::fromStdString(series_.seriesUid)}};
    if (!worker_->retrieve(server(web), OrthancServer::kPassword, cache.path(), items)) {
      fail("retrieve " + std::to_string(round) + ": the worker was busy");
      return;
    }
    if (atOnce) worker_->cancel();
    if (!waitFor([&] { return outcome || destroyed; }, 120000)) fail("retrieve " + std::to_string(round) + ": timed out");
    QApplication::processEvents();  // what the job still queued (a destroyed worker's last signal)
    if (outcome == 2) {
      ++r_.retrievesCompleted;
      ++(web ? r_.completedWeb : r_.completedDimse);
      if (!complete) ++r_.completedDespiteCancel;
    } else if (outcome == 3) {
      ++r_.retrievesFailed;
    } else {
      ++r_.retrievesCancelled;  // cancelled, or the worker destroyed before it said so
    }
    if (destroyed) ++r_.workersDestroyed;
    ++r_.retrievesDone;
  }

  const Options& o_;
  Report& r_;
  std::mt19937 random_;
  std::unique_ptr<ui::MainWindow> window_;
  std::unique_ptr<OrthancServer> server_;
  std::unique_ptr<ui::PacsWorker> worker_;
  pacstest::WrittenSeries series_;
};

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += char(c);
    else if (c < 0x20) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\u%04x", c);
      out += hex;
    } else out += char(c);
  }
  return out + "\"";
}

double growthPercent(const Report& r) {
  return r.rssAfter5thMiB > 0 ? 100.0 * (r.rssEndMiB - r.rssAfter5thMiB) / r.rssAfter5thMiB : 0;
}

std::string rssList(const Report& r) {
  std::string out = "[";
  char item[32];
  for (size_t i = 0; i < r.rssPerStudyMiB.size(); ++i) {
    std::snprintf(item, sizeof item, "%s%.1f", i ? ", " : "", r.rssPerStudyMiB[i]);
    out += item;
  }
  return out + "]";
}

// From the sample after study N/2 to the last: what still grows once every first-time cost
// (the first few windows' fonts, GL programs, caches) is paid.
double secondHalfGrowthPercent(const Report& r) {
  const auto& v = r.rssPerStudyMiB;
  if (v.size() < 4) return 0;
  const double from = v[v.size() / 2 - 1];
  return 100.0 * (v.back() - from) / from;
}

// key=value lines through the pipe, read back by the parent.
std::string serialize(const Report& r) {
  std::ostringstream s;
  s << "studies_done=" << r.studiesDone << "\nstudies_failed=" << r.studiesFailed << "\nwindows_made=" << r.windowsMade
    << "\nmeasurements_placed=" << r.measurementsPlaced << "\nmeasurements_undone=" << r.measurementsUndone
    << "\nretrieves_done=" << r.retrievesDone << "\nretrieves_cancelled=" << r.retrievesCancelled
    << "\nretrieves_completed=" << r.retrievesCompleted << "\nretrieves_failed=" << r.retrievesFailed
    << "\ncompleted_web=" << r.completedWeb << "\ncompleted_dimse=" << r.completedDimse
    << "\ncompleted_despite_cancel=" << r.completedDespiteCancel << "\nworkers_destroyed=" << r.workersDestroyed
    << "\nrss_start_mib=" << r.rssStartMiB << "\nrss_after_5th_study_mib=" << r.rssAfter5thMiB
    << "\nrss_end_mib=" << r.rssEndMiB << "\nrss_per_study_mib=" << rssList(r) << "\nrss_peak_mib=" << r.rssPeakMiB << "\nrss_growth_percent=" << growthPercent(r)
    << "\nrss_growth_second_half_percent=" << secondHalfGrowthPercent(r)
    << "\nfds_process_start=" << r.fdsProcessStart << "\nfds_start=" << r.fdsStart << "\nfds_end=" << r.fdsEnd
    << "\nthreads_process_start=" << r.threadsProcessStart << "\nthreads_start=" << r.threadsStart
    << "\nthreads_end=" << r.threadsEnd << "\nwall_s=" << r.wallS << "\nstopped_at_limit=" << (r.stoppedAtLimit ? "true" : "false")
    << "\northanc=" << jsonString(r.orthanc) << "\nfirst_failure=" << jsonString(r.firstFailure) << "\n";
  return s.str();
}

int child(int argc, char** argv, const Options& o, int out) {
  Report r;
  gTrim = o.trim;
  r.fdsProcessStart = openFds();
  r.threadsProcessStart = threads();
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SightlineBench");
  QApplication::setApplicationName("bench_soak");
  QTemporaryDir settings;  // recent folders and autosaves: the bench's, never the user's
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
  qputenv("XDG_STATE_HOME", (settings.path() + "/state").toLocal8Bit());
  Soak(o, r).run();
  const std::string text = serialize(r);
  if (::write(out, text.data(), text.size()) != ssize_t(text.size())) return 3;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    for (bench::Args args(argc, argv); args.next();) {
      if (args.is("--studies")) o.studies = std::max(1, std::stoi(args.value()));
      else if (args.is("--retrieves")) o.retrieves = std::max(0, std::stoi(args.value()));
      else if (args.is("--recreate-every")) o.recreateEvery = std::max(1, std::stoi(args.value()));
      else if (args.is("--max-seconds")) o.maxSeconds = std::stod(args.value());
      else if (args.is("--seed")) o.seed = unsigned(std::stoul(args.value()));
      else if (args.is("--json")) o.json = true;
      else if (args.is("--trim")) o.trim = true;
      else if (args.is("--no-fork")) o.noFork = true;
      else args.unknown();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "error: %s\nusage: bench_soak [--studies N] [--retrieves M] [--recreate-every K] [--max-seconds S] "
                 "[--seed S] [--trim] [--no-fork] [--json]\n",
                 e.what());
    return 2;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "error: bench_soak needs an X display (e.g. Xvfb)\n");
    return 2;
  }
  int pipeFds[2];
  if (::pipe(pipeFds) != 0) return 3;
  std::fflush(nullptr);
  const pid_t pid = o.noFork ? 0 : ::fork();
  if (pid < 0) return 3;
  if (pid == 0 && o.noFork) {
    if (child(argc, argv, o, pipeFds[1]) != 0) return 3;
    ::close(pipeFds[1]);
    // The report through the pipe: fine while it fits the pipe's buffer (a few KiB here).
  } else if (pid == 0) {
    ::close(pipeFds[0]);
    // A hang past the limit and every per-step timeout (60 s per open, 120 s per retrieve) ends
    // the child by SIGALRM, reported as a hang, not a crash.
    ::alarm(unsigned(std::max(0.0, o.maxSeconds)) + 300);
    const int rc = child(argc, argv, o, pipeFds[1]);
    ::close(pipeFds[1]);
    std::fflush(nullptr);
    ::_exit(rc);
  }
  if (!o.noFork) ::close(pipeFds[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipeFds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, size_t(n));
  ::close(pipeFds[0]);
  int status = 0;
  if (!o.noFork) ::waitpid(pid, &status, 0);
  const bool hung = WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM;
  const bool crashed = !hung && (WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0) || text.empty());
  std::vector<std::pair<std::string, std::string>> fields;
  fields.emplace_back("crashes", crashed ? "1" : "0");
  fields.emplace_back("hung", hung ? "true" : "false");
  if (WIFSIGNALED(status)) fields.emplace_back("signal", std::to_string(WTERMSIG(status)));
  fields.emplace_back("studies", std::to_string(o.studies));
  fields.emplace_back("retrieves", std::to_string(o.retrieves));
  fields.emplace_back("recreate_every", std::to_string(o.recreateEvery));
  fields.emplace_back("max_seconds", std::to_string(o.maxSeconds));
  fields.emplace_back("seed", std::to_string(o.seed));
  fields.emplace_back("trim", o.trim ? "true" : "false");
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (const auto eq = line.find('='); eq != std::string::npos) fields.emplace_back(line.substr(0, eq), line.substr(eq + 1));
  if (o.json) {
    std::string out = "{";
    for (size_t i = 0; i < fields.size(); ++i) out += (i ? ", " : "") + jsonString(fields[i].first) + ": " + fields[i].second;
    std::printf("%s}\n", out.c_str());
  } else {
    for (const auto& [k, v] : fields) std::printf("%-26s %s\n", k.c_str(), v.c_str());
  }
  return crashed || hung ? 1 : 0;
}
