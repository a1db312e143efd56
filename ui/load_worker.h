// Loads DICOM folders off the GUI thread: scan a folder, then load one series, reporting
// progress and honouring Cancel. Results come back as queued signals on the GUI thread;
// one job at a time.
#pragma once
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "io/series.h"

class QThread;

namespace ui {

class LoadWorker : public QObject {
  Q_OBJECT
 public:
  explicit LoadWorker(QObject* parent = nullptr);
  ~LoadWorker() override;  // cancels and waits for a running job

  bool busy() const { return thread_ != nullptr && !jobDone_; }
  // Both return false (and do nothing) while a job runs.
  bool scan(const QString& path);
  bool load(const io::SeriesInfo& series, const QString& label);
  void cancel() { cancel_ = true; }

 signals:
  void progress(double fraction, const QString& stage);
  void scanned(const QString& path, const std::vector<io::SeriesInfo>& series);
  void loaded(const std::shared_ptr<const io::Volume>& volume, const QString& label);
  // message: one line for the dialog; details: what was being done, for "Show Details".
  void failed(const QString& message, const QString& details);
  void cancelled();

 private:
  // job() runs on the worker thread and returns what to emit; it is emitted after the job
  // counts as done, so a slot may start the next job right away.
  using Deliver = std::function<void()>;
  bool start(const QString& what, std::function<Deliver()> job);
  io::Progress progressReporter(const QString& stage);

  QThread* thread_ = nullptr;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> jobDone_{false};
};

}  // namespace ui
