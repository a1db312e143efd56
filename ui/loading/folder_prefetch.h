// The folder named on the command line, read on a thread started at process start, before Qt,
// the GL probe and the window are built, so that the reading overlaps the start-up (issue 24):
// the scan with the Series dock's listing and, where the series to open is decided without
// asking the reader (ui/loading/folder_listing: seriesOpenedUnasked), its load. LoadWorker
// takes what it read instead of reading the folder again: the first scan of the same folder
// (same canonical path) takes the listing, the load of the same series UID the volume, each
// waiting on the worker's thread while forwarding the progress and honouring Cancel. What is
// taken is gone (no second copy of the volume); once cancelled, passed over or taken it
// offers nothing more, so any later open reads the folder afresh.
#pragma once
#include <QString>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "io/series.h"
#include "render/ray_cast_tables.h"
#include "ui/series/study_listing.h"

namespace ui {

class FolderPrefetch {
 public:
  // Starts reading at once; chooseAutomatically as MainWindow::setChooseSeriesAutomatically.
  FolderPrefetch(const QString& path, bool chooseAutomatically);
  FolderPrefetch(const FolderPrefetch&) = delete;
  FolderPrefetch& operator=(const FolderPrefetch&) = delete;
  ~FolderPrefetch();  // cancels and joins: no thread outlives its owner

  bool isFor(const QString& path) const;

  // Both block the calling thread until the prefetch has got that far, calling progress
  // (io's contract: false cancels the prefetch, then io::Cancelled is thrown) every few ms;
  // a failed scan or load rethrows what io threw.
  // The listing, to the first caller; nullopt after that or once cancelled.
  std::optional<StudyListing> takeListing(const io::Progress& progress);
  // The volume of series `uid` to the first caller; nullptr when the prefetch has none for
  // it, and then it stops and lets go of what it loaded.
  std::shared_ptr<const io::Volume> takeVolume(const std::string& uid, const io::Progress& progress);

  // Where the CPU ray caster will draw the volume: its tables (render::RayCastTablesJob: space
  // leaping, and the shading normals where `shaded` says so, asked on the prefetch's thread
  // once the volume is in) start as soon as it is loaded, while the window still starts, and
  // go with it.
  void startRayCastTables(std::function<bool(const io::Volume&)> shaded);
  // The job for the volume takeVolume handed out, once; null where none was started.
  std::shared_ptr<render::RayCastTablesJob> takeRayCastTables();

 private:
  void run(const std::string& path);
  io::Progress reporter(std::atomic<double>& fraction);
  void await(std::unique_lock<std::mutex>& lock, const bool& ready, const std::atomic<double>& fraction,
             const io::Progress& progress);
  void stop(std::unique_lock<std::mutex>& lock);
  void startRayCastTablesLocked();

  const QString canonicalPath_;
  const bool chooseAutomatically_;
  std::atomic<bool> cancel_{false};
  std::atomic<double> scanFraction_{0}, loadFraction_{0};

  std::mutex mutex_;  // guards what follows
  std::condition_variable changed_;
  bool scanDone_ = false, finished_ = false, listingTaken_ = false, volumeTaken_ = false;
  StudyListing listing_;
  std::exception_ptr scanError_, loadError_;
  std::string loadUid_;  // the series it loads; empty when it loads none
  std::shared_ptr<const io::Volume> volume_;
  std::function<bool(const io::Volume&)> shaded_;  // set: the tables are wanted
  std::shared_ptr<render::RayCastTablesJob> tables_;

  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace ui
