#include "ui/loading/load_worker.h"

#include <QMetaType>
#include <exception>
#include <optional>
#include <utility>

#include "ui/loading/folder_listing.h"

Q_DECLARE_METATYPE(std::vector<io::SeriesInfo>)
Q_DECLARE_METATYPE(std::shared_ptr<const io::Volume>)
Q_DECLARE_METATYPE(ui::StudyListing)

namespace ui {

LoadWorker::LoadWorker(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::vector<io::SeriesInfo>>();
  qRegisterMetaType<std::shared_ptr<const io::Volume>>();
  qRegisterMetaType<ui::StudyListing>();
}

LoadWorker::~LoadWorker() { runner_.stop(); }

io::Progress LoadWorker::progressReporter(const QString& stage) {
  // Throttled to whole percents: a scan reports per file, the GUI needs far fewer updates.
  auto lastPercent = std::make_shared<int>(-1);
  return [this, stage, lastPercent](double fraction) {
    const int percent = static_cast<int>(fraction * 100);
    if (percent != *lastPercent) {
      *lastPercent = percent;
      emit progress(fraction, stage);
    }
    return !runner_.cancelRequested();
  };
}

bool LoadWorker::start(const QString& what, JobRunner::Job job) {
  return runner_.start(std::move(job), [this, what](std::exception_ptr error) -> JobRunner::Deliver {
    try {
      std::rethrow_exception(error);
    } catch (const io::Cancelled&) {
      return [this] { emit cancelled(); };
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      return [this, what, message] { emit failed(message, QString("%1\n\n%2").arg(what, message)); };
    }
  });
}

bool LoadWorker::scan(const QString& path) {
  if (busy()) return false;
  if (prefetch_ && !prefetch_->isFor(path)) prefetch_.reset();  // another folder: not read twice at once
  return start(QString("While scanning the folder:\n%1").arg(path), [this, path, prefetch = prefetch_]() -> JobRunner::Deliver {
    const io::Progress progress = progressReporter("Scanning");
    std::optional<StudyListing> taken = prefetch ? prefetch->takeListing(progress) : std::nullopt;
    StudyListing listing = taken ? std::move(*taken)
                                 : listFolder(path.toStdString(), progress, [this] { return runner_.cancelRequested(); });
    return [this, path, listing] {
      emit listed(path, listing);
      emit scanned(path, listing.series);
    };
  });
}

bool LoadWorker::load(const io::SeriesInfo& series, const QString& label) {
  if (busy()) return false;
  std::shared_ptr<FolderPrefetch> prefetch = std::move(prefetch_);  // offered to this one load only
  if (prefetch && !prefetch->isFor(label)) prefetch.reset();
  const QString what = QString("While loading series %1 (%2 images) from:\n%3")
                           .arg(QString::fromStdString(series.uid))
                           .arg(series.images)
                           .arg(label);
  return start(what, [this, series, label, prefetch]() -> JobRunner::Deliver {
    const io::Progress progress = progressReporter("Loading");
    std::shared_ptr<const io::Volume> volume = prefetch ? prefetch->takeVolume(series.uid, progress) : nullptr;
    std::shared_ptr<render::RayCastTablesJob> tables = volume ? prefetch->takeRayCastTables() : nullptr;
    if (!volume) volume = io::loadSeries(series, progress);
    return [this, volume, label, tables] {
      rayCastTables_ = tables;
      emit loaded(volume, label);
    };
  });
}

}  // namespace ui
