// Loads DICOM folders off the GUI thread: scan a folder, then load one series, reporting
// progress and honouring Cancel. Results come back as queued signals on the GUI thread;
// one job at a time. A start-up prefetch (ui/loading/folder_prefetch), when given, answers
// the first scan of its folder and the load after it with what it read already.
#pragma once
#include <QObject>
#include <QString>
#include <memory>
#include <utility>
#include <vector>

#include "io/series.h"
#include "ui/loading/folder_prefetch.h"
#include "ui/loading/job_runner.h"
#include "ui/series/study_listing.h"

namespace ui {

class LoadWorker : public QObject {
  Q_OBJECT
 public:
  explicit LoadWorker(QObject* parent = nullptr);
  ~LoadWorker() override;  // cancels and waits for a running job

  bool busy() const { return runner_.busy(); }
  // Both return false (and do nothing) while a job runs.
  bool scan(const QString& path);
  bool load(const io::SeriesInfo& series, const QString& label);
  void cancel() { runner_.cancel(); }
  // Held until the next scan, which takes it when it is for the same folder (else it is
  // dropped, its reading cancelled), and the load after that scan, whatever it loads.
  void setPrefetch(std::unique_ptr<FolderPrefetch> prefetch) { prefetch_ = std::move(prefetch); }
  // The CPU ray caster's tables the prefetch started for the volume `loaded` just handed out
  // (null: none), for the series' VTK data (render::VtkVolume::rayCastTables); once.
  std::shared_ptr<render::RayCastTablesJob> takeRayCastTables() { return std::move(rayCastTables_); }

 signals:
  void progress(double fraction, const QString& stage);
  void scanned(const QString& path, const std::vector<io::SeriesInfo>& series);
  void listed(const QString& path, const ui::StudyListing& listing);  // just before scanned
  void loaded(const std::shared_ptr<const io::Volume>& volume, const QString& label);
  // message: one line for the dialog; details: what was being done, for "Show Details".
  void failed(const QString& message, const QString& details);
  void cancelled();

 private:
  bool start(const QString& what, JobRunner::Job job);
  io::Progress progressReporter(const QString& stage);

  JobRunner runner_;
  std::shared_ptr<FolderPrefetch> prefetch_;  // shared with the job that takes it
  std::shared_ptr<render::RayCastTablesJob> rayCastTables_;
};

}  // namespace ui
