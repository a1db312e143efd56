#include "ui/load_worker.h"

#include <QMetaType>
#include <QThread>
#include <exception>

Q_DECLARE_METATYPE(std::vector<io::SeriesInfo>)
Q_DECLARE_METATYPE(std::shared_ptr<const io::Volume>)

namespace ui {

LoadWorker::LoadWorker(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::vector<io::SeriesInfo>>();
  qRegisterMetaType<std::shared_ptr<const io::Volume>>();
}

LoadWorker::~LoadWorker() {
  if (!thread_) return;
  cancel_ = true;
  thread_->wait();
  delete thread_;
}

io::Progress LoadWorker::progressReporter(const QString& stage) {
  // Throttled to whole percents: a scan reports per file, the GUI needs far fewer updates.
  auto lastPercent = std::make_shared<int>(-1);
  return [this, stage, lastPercent](double fraction) {
    const int percent = static_cast<int>(fraction * 100);
    if (percent != *lastPercent) {
      *lastPercent = percent;
      emit progress(fraction, stage);
    }
    return !cancel_.load();
  };
}

bool LoadWorker::start(const QString& what, std::function<Deliver()> job) {
  if (busy()) return false;
  if (thread_) {  // the previous job delivered its result; its thread is ending
    thread_->wait();
    delete thread_;
  }
  cancel_ = false;
  jobDone_ = false;
  thread_ = QThread::create([this, what, job] {
    Deliver deliver;
    try {
      deliver = job();
    } catch (const io::Cancelled&) {
      deliver = [this] { emit cancelled(); };
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      deliver = [this, what, message] { emit failed(message, QString("%1\n\n%2").arg(what, message)); };
    }
    jobDone_ = true;
    deliver();
  });
  thread_->start();
  return true;
}

bool LoadWorker::scan(const QString& path) {
  return start(QString("While scanning the folder:\n%1").arg(path), [this, path]() -> Deliver {
    const auto series = io::scanFolder(path.toStdString(), progressReporter("Scanning"));
    return [this, path, series] { emit scanned(path, series); };
  });
}

bool LoadWorker::load(const io::SeriesInfo& series, const QString& label) {
  const QString what = QString("While loading series %1 (%2 images) from:\n%3")
                           .arg(QString::fromStdString(series.uid))
                           .arg(series.images)
                           .arg(label);
  return start(what, [this, series, label]() -> Deliver {
    std::shared_ptr<const io::Volume> volume = io::loadSeries(series, progressReporter("Loading"));
    return [this, volume, label] { emit loaded(volume, label); };
  });
}

}  // namespace ui
