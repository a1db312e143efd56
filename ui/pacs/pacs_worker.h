// PACS work off the GUI thread: query studies and series, retrieve series into the local
// cache with progress and Cancel, store files. Each job runs on its own QThread and makes
// its own pacs::Client there (a client belongs to one thread; DICOMweb's Qt Network
// session needs the thread that made it). Results come back as queued signals on the GUI
// thread; one job at a time.
#pragma once
#include <QObject>
#include <QString>
#include <QStringList>
#include <vector>

#include "pacs/client.h"
#include "pacs/query.h"
#include "pacs/servers_file.h"
#include "ui/loading/job_runner.h"

namespace ui {

class PacsWorker : public QObject {
  Q_OBJECT
 public:
  // One series to retrieve into the cache (cacheRoot/<study>/<series>, ui/pacs/pacs_cache.h).
  struct Item {
    QString studyUid, seriesUid;
  };

  explicit PacsWorker(QObject* parent = nullptr);
  ~PacsWorker() override;  // cancels and waits for a running job

  bool busy() const { return runner_.busy(); }
  void setTimeout(double seconds) { timeoutS_ = seconds; }
  // A job's deadline (from its start) and the minimum transfer rate, as `pacs --deadline`
  // and `--min-rate` (pacs::ClientOptions' defaults unless set; 0 turns one off).
  void setTransferLimits(double deadlineS, double minRateKBps) {
    deadlineS_ = deadlineS;
    minRateKBps_ = minRateKBps;
  }

  // Each returns false (and does nothing) while a job runs. The password is only handed to
  // the client (pacs::makeClient); it is never kept beyond the job.
  bool findStudies(const pacs::Server& server, const QString& password, const pacs::StudyQuery& query);
  bool findSeries(const pacs::Server& server, const QString& password, const QString& studyUid);
  // Asks the server how many images each series has, then retrieves them one after the
  // other; a series is marked complete in the cache only when every listed image is there.
  bool retrieve(const pacs::Server& server, const QString& password, const QString& cacheRoot,
                const std::vector<Item>& items);
  bool store(const pacs::Server& server, const QString& password, const QStringList& files);
  void cancel() { runner_.cancel(); }

 signals:
  void studiesFound(const std::vector<pacs::StudyRecord>& studies);
  void seriesFound(const QString& studyUid, const std::vector<pacs::SeriesRecord>& series);
  void progress(int received, int expected);  // over the whole job; expected -1 when unknown
  void retrieved(int images, int newImages);  // every series complete in the cache
  void stored(int accepted);
  void failed(const QString& message);
  void cancelled(int received);

 private:
  bool start(JobRunner::Job job);
  pacs::ClientOptions options() const;  // for a job's client, made on its thread

  JobRunner runner_;
  double timeoutS_ = 30;
  double deadlineS_ = pacs::ClientOptions{}.deadlineS, minRateKBps_ = pacs::ClientOptions{}.minRateKBps;
};

}  // namespace ui
