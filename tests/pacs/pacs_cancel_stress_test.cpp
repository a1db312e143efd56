// The GUI's retrieve-and-cancel path, over and over, against a real Orthanc: ui::PacsWorker
// (its job on ui::JobRunner's QThread, its own pacs::Client made there, the cancel flag it
// polls after every image) driven from the main thread's event loop exactly as the PACS dialog
// drives it (queued signals, Cancel from the progress slot, the next Retrieve started as soon
// as the last one ended, the worker destroyed while it retrieves, as closing the dialog's
// parent does). Over DICOMweb and DIMSE alternately, with the cancel at a seeded random point:
// at a given image, at once (during the series query or the association's set-up), after the
// last image (racing the association's release and the completeness marker), or by destroying
// the worker. Built without widgets, so the ASan and ThreadSanitizer stages run it too
// (docs/reliability.md, "The cancel path").
//
//   pacs_cancel_stress [--runs N] [--seed S]   (defaults: 24 rounds, seed 20251222)
//
// Every round must end with exactly one outcome (cancelled, or retrieved when the cancel came
// after the job's last check), no error, only complete images under final names, and the
// completeness marker exactly when every image arrived.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "pacs/client.h"
#include "tests/pacs/orthanc_server.h"
#include "tests/pacs/pacs_fixture.h"
#include "ui/pacs/pacs_cache.h"
#include "ui/pacs/pacs_worker.h"

namespace fs = std::filesystem;
using pacstest::OrthancServer;

namespace {

int gRuns = 24;
unsigned gSeed = 20251222;

// Runs the event loop as the application would until condition holds (or timeoutMs passes).
bool waitFor(const std::function<bool()>& condition, int timeoutMs = 120000) {
  QElapsedTimer elapsed;
  elapsed.start();
  QTimer poll;  // wakes the loop to look at the condition again
  poll.start(2);
  while (!condition()) {
    if (elapsed.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  }
  return true;
}

enum class When { AtImage, AtOnce, AfterLastImage, DestroyWorker };
const char* name(When w) {
  switch (w) {
    case When::AtImage: return "at-image";
    case When::AtOnce: return "at-once";
    case When::AfterLastImage: return "after-last-image";
    case When::DestroyWorker: return "destroy-worker";
  }
  return "?";
}

// What the main thread saw of one job, through queued signals.
struct Seen {
  int progress = 0, cancelled = 0, retrieved = 0, failed = 0, cancelledAt = -1;
  std::string failure;
  int outcomes() const { return cancelled + retrieved + failed; }
};

class CancelStress : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string why = OrthancServer::missingReason(); !why.empty()) GTEST_SKIP() << why;
    pacstest::ensureQtApplication();
    large_ = pacstest::phantomSeries("interrupted-256x256x160", {256, 256, 160}, {});  // shared with pacs_interrupted_retrieve
    small_ = pacstest::phantomSeries("cancel-stress-64x64x12", {64, 64, 12}, {});
    server_ = std::make_unique<OrthancServer>(pacstest::scratchFolder("orthanc-cancel-stress"),
                                              pacstest::seededStorage("cancel-stress", {large_, small_}));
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

  pacstest::WrittenSeries large_, small_;
  std::unique_ptr<OrthancServer> server_;
};

TEST_F(CancelStress, RetrieveAndCancelOverAndOverLeavesConsistentCaches) {
  std::mt19937 random(gSeed);
  QObject context;  // the dialog's stand-in: lives on the main thread, receives the queued signals
  std::unique_ptr<ui::PacsWorker> worker;
  Seen seen;
  auto makeWorker = [&] {
    worker = std::make_unique<ui::PacsWorker>();
    worker->setTimeout(30);
    QObject::connect(worker.get(), &ui::PacsWorker::progress, &context, [&](int received, int) {
      seen.progress = std::max(seen.progress, received);
    });
    QObject::connect(worker.get(), &ui::PacsWorker::cancelled, &context, [&](int received) {
      ++seen.cancelled;
      seen.cancelledAt = received;
    });
    QObject::connect(worker.get(), &ui::PacsWorker::retrieved, &context, [&](int, int) { ++seen.retrieved; });
    QObject::connect(worker.get(), &ui::PacsWorker::failed, &context, [&](const QString& m) {
      ++seen.failed;
      seen.failure = m.toStdString();
    });
  };
  makeWorker();

  std::map<std::string, int> tally;
  const auto started = std::chrono::steady_clock::now();
  for (int round = 0; round < gRuns; ++round) {
    const bool web = round % 2 == 0;
    const When when = When(std::uniform_int_distribution<int>(0, 3)(random));
    // The after-last-image case retrieves the small series in full; the others cut the large one.
    const pacstest::WrittenSeries& series = when == When::AfterLastImage ? small_ : large_;
    const int total = int(series.files.size());
    const int cancelAt = std::uniform_int_distribution<int>(1, 40)(random);
    std::string what = "round " + std::to_string(round) + " (seed " + std::to_string(gSeed) + "): ";
    what += std::string(web ? "web" : "dimse") + ", cancel " + name(when);
    if (when == When::AtImage || when == When::DestroyWorker) what += " " + std::to_string(cancelAt);
    SCOPED_TRACE(what);
    const QString root = QString::fromStdString(pacstest::scratchFolder("cancel-stress-round"));
    const QString study = QString::fromStdString(series.studyUid), uid = QString::fromStdString(series.seriesUid);
    const ui::PacsCache cache(root);
    const std::string folder = cache.seriesFolder(study, uid).toStdString();

    seen = Seen{};
    if (!worker) makeWorker();
    // Cancel from the progress slot on the main thread, as the dialog's Cancel button does.
    QMetaObject::Connection trigger;
    bool destroyed = false;
    if (when == When::AtImage || when == When::AfterLastImage || when == When::DestroyWorker) {
      const int at = when == When::AfterLastImage ? total : cancelAt;
      trigger = QObject::connect(worker.get(), &ui::PacsWorker::progress, &context, [&, at](int received, int) {
        if (received < at || destroyed) return;
        if (when == When::DestroyWorker) {
          destroyed = true;
          worker.reset();  // cancels and waits for the job (~PacsWorker), on the main thread
        } else {
          worker->cancel();
        }
      });
    }
    ASSERT_TRUE(worker->retrieve(server(web), OrthancServer::kPassword, root, {{study, uid}}));
    if (when == When::AtOnce) worker->cancel();
    ASSERT_TRUE(waitFor([&] { return destroyed || seen.outcomes() > 0; })) << "the retrieve neither ended nor was cancelled";
    if (worker) QObject::disconnect(trigger);
    QCoreApplication::processEvents();  // anything the job still queued

    EXPECT_EQ(seen.failed, 0) << seen.failure;
    EXPECT_LE(seen.outcomes(), 1);
    const bool complete = cache.isComplete(study, uid);
    const int files = fs::exists(folder) ? pacstest::filesEndingWith(folder, ".dcm") : 0;
    EXPECT_EQ(fs::exists(folder) ? pacstest::filesEndingWith(folder, ".partial") : 0, 0);
    if (seen.retrieved) {
      EXPECT_TRUE(complete);
      EXPECT_EQ(files, total);
      EXPECT_EQ(when, When::AfterLastImage) << "a cancel before the last image let the retrieve complete";
    } else {
      EXPECT_FALSE(complete) << "a cancelled retrieve marked the series complete";
      EXPECT_LE(files, total);
      if (!destroyed) {
        EXPECT_EQ(seen.cancelled, 1);
      }
      if (when == When::AtImage) {
        EXPECT_GE(files, cancelAt);
        EXPECT_LT(files, total) << "the cancel came too late to test anything";
      }
    }
    if (files > 0) {  // every file under a final name is a whole image of the series
      const auto scanned = io::scanFolder(folder);
      ASSERT_EQ(scanned.size(), 1u);
      EXPECT_EQ(scanned[0].images, files);
    }
    ++tally[std::string(web ? "web " : "dimse ") + name(when) + (seen.retrieved ? " (retrieved)" : " (cancelled)")];
    fs::remove_all(root.toStdString());
    if (HasFatalFailure()) return;
  }
  worker.reset();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("cancel stress: %d rounds (seed %u) in %.1f s\n", gRuns, gSeed, seconds);
  for (const auto& [what, n] : tally) std::printf("  %3d x %s\n", n, what.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0) gRuns = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--seed") == 0) gSeed = unsigned(std::strtoul(argv[i + 1], nullptr, 10));
  }
  return RUN_ALL_TESTS();
}
