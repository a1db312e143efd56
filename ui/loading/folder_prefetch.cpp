#include "ui/loading/folder_prefetch.h"

#include <QFileInfo>
#include <chrono>
#include <utility>

#include "ui/loading/folder_listing.h"

namespace ui {

FolderPrefetch::FolderPrefetch(const QString& path, bool chooseAutomatically)
    : canonicalPath_(QFileInfo(path).canonicalFilePath()),
      chooseAutomatically_(chooseAutomatically),
      // The path as MainWindow::openFolder hands it to the scan, so the files are named alike.
      thread_([this, absolute = QFileInfo(path).absoluteFilePath().toStdString()] { run(absolute); }) {}

FolderPrefetch::~FolderPrefetch() {
  cancel_ = true;
  thread_.join();
}

bool FolderPrefetch::isFor(const QString& path) const {
  const QString canonical = QFileInfo(path).canonicalFilePath();
  return !canonical.isEmpty() && canonical == canonicalPath_;
}

io::Progress FolderPrefetch::reporter(std::atomic<double>& fraction) {
  return [this, &fraction](double f) {
    fraction = f;
    return !cancel_.load();
  };
}

void FolderPrefetch::run(const std::string& path) {
  std::optional<io::SeriesInfo> toLoad;
  {
    StudyListing listing;
    std::exception_ptr error;
    try {
      listing = listFolder(path, reporter(scanFraction_), [this] { return cancel_.load(); });
      if (const auto chosen = seriesOpenedUnasked(listing.series, chooseAutomatically_)) toLoad = listing.series[*chosen];
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    listing_ = std::move(listing);
    scanError_ = error;
    scanDone_ = true;
    if (toLoad) loadUid_ = toLoad->uid;
  }
  changed_.notify_all();
  std::shared_ptr<const io::Volume> volume;
  std::exception_ptr error;
  if (toLoad && !cancel_) {
    try {
      volume = io::loadSeries(*toLoad, reporter(loadFraction_));
    } catch (...) {
      error = std::current_exception();
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!cancel_) volume_ = std::move(volume);
    loadError_ = error;
    finished_ = true;
    startRayCastTablesLocked();
  }
  changed_.notify_all();
}

void FolderPrefetch::await(std::unique_lock<std::mutex>& lock, const bool& ready, const std::atomic<double>& fraction,
                           const io::Progress& progress) {
  for (;;) {
    const bool done = ready;  // read before reporting, so a Cancel already pressed still counts
    if (progress && !progress(fraction.load())) {
      stop(lock);
      throw io::Cancelled();
    }
    if (done) return;
    changed_.wait_for(lock, std::chrono::milliseconds(25));
  }
}

void FolderPrefetch::stop(std::unique_lock<std::mutex>& lock) {
  cancel_ = true;
  changed_.wait(lock, [this] { return finished_; });
  volume_.reset();
  tables_.reset();
}

void FolderPrefetch::startRayCastTables(std::function<bool(const io::Volume&)> shaded) {
  std::lock_guard<std::mutex> lock(mutex_);
  shaded_ = std::move(shaded);
  startRayCastTablesLocked();  // the volume may be in already
}

void FolderPrefetch::startRayCastTablesLocked() {
  if (!finished_ || !volume_ || tables_ || !shaded_) return;
  if (const auto voxels = render::rayCastVoxels(*volume_))
    // One thread: the other core is the GUI thread's, still starting the window (measured:
    // 0.09 s sooner to the first image than two); the first frame takes what is left.
    tables_ = std::make_shared<render::RayCastTablesJob>(*voxels, shaded_(*volume_), true, render::defaultRayCastThreads(), 1,
                                                         volume_);
}

std::shared_ptr<render::RayCastTablesJob> FolderPrefetch::takeRayCastTables() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(tables_);
}

std::optional<StudyListing> FolderPrefetch::takeListing(const io::Progress& progress) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (listingTaken_ || cancel_) return std::nullopt;
  listingTaken_ = true;
  await(lock, scanDone_, scanFraction_, progress);
  if (scanError_) std::rethrow_exception(scanError_);
  return std::move(listing_);
}

std::shared_ptr<const io::Volume> FolderPrefetch::takeVolume(const std::string& uid, const io::Progress& progress) {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool first = !volumeTaken_ && !cancel_;
  volumeTaken_ = true;
  if (first) await(lock, scanDone_, scanFraction_, progress);
  if (!first || loadUid_.empty() || loadUid_ != uid) {
    stop(lock);
    return nullptr;
  }
  await(lock, finished_, loadFraction_, progress);
  if (loadError_) std::rethrow_exception(loadError_);
  return std::move(volume_);
}

}  // namespace ui
