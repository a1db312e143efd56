#include "ui/loading/job_runner.h"

#include <QThread>
#include <utility>

namespace ui {

void JobRunner::stop() {
  cancel_ = true;
  join();
}

void JobRunner::join() {
  if (!thread_) return;
  thread_->wait();
  delete thread_;
  thread_ = nullptr;
}

bool JobRunner::start(Job job, OnError onError) {
  if (busy()) return false;
  join();  // the previous job delivered its result; its thread is ending
  cancel_ = false;
  jobDone_ = false;
  thread_ = QThread::create([this, job = std::move(job), onError = std::move(onError)] {
    Deliver deliver;
    try {
      deliver = job();
    } catch (...) {
      deliver = onError(std::current_exception());
    }
    jobDone_ = true;
    deliver();
  });
  thread_->start();
  return true;
}

}  // namespace ui
