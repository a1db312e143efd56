// One job at a time on its own QThread, for the workers that keep slow work off the GUI
// thread (ui/loading/load_worker, ui/pacs/pacs_worker, ui/segment/segment_tool). The job returns
// what to deliver (emitting the owner's signals, or a call queued to the GUI thread); an exception it throws is mapped by
// the owner's own handler, because each worker has its own cancel exception and its own
// failure signal. The result is delivered after the job counts as done, so a slot may start
// the next job at once.
#pragma once
#include <atomic>
#include <exception>
#include <functional>

class QThread;

namespace ui {

class JobRunner {
 public:
  using Deliver = std::function<void()>;
  // Both run on the worker thread.
  using Job = std::function<Deliver()>;
  using OnError = std::function<Deliver(std::exception_ptr)>;

  JobRunner() = default;
  JobRunner(const JobRunner&) = delete;
  JobRunner& operator=(const JobRunner&) = delete;
  ~JobRunner() { stop(); }

  bool busy() const { return thread_ != nullptr && !jobDone_; }
  // Returns false (and does nothing) while a job runs.
  bool start(Job job, OnError onError);
  void cancel() { cancel_ = true; }
  // Cancels and waits for a running job; an owner whose job uses it calls this first thing
  // in its destructor, before its own members go.
  void stop();
  // What the job polls: has cancel() been called since it started?
  bool cancelRequested() const { return cancel_.load(); }
  // The same, for a job that hands the flag on (segment::GrowOptions::cancel).
  const std::atomic<bool>* cancelFlag() const { return &cancel_; }

 private:
  void join();

  QThread* thread_ = nullptr;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> jobDone_{false};
};

}  // namespace ui
