// The workers' job runner (ui/loading/job_runner.h) alone, without a window: one job at a time, the
// job's result delivered after busy() turns false (so a slot may start the next job), each
// exception mapped by the owner's handler, cancel() seen by the running job, and the
// destructor waiting for a job that only ends when cancelled.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "ui/loading/job_runner.h"

namespace {

using ui::JobRunner;

// What a job delivered, set once on the worker thread.
struct Outcome {
  std::promise<std::string> what;
  std::future<std::string> future = what.get_future();
  std::string get() { return future.get(); }
};

JobRunner::OnError mapError(Outcome& out) {
  return [&out](std::exception_ptr error) -> JobRunner::Deliver {
    try {
      std::rethrow_exception(error);
    } catch (int received) {  // a worker's own cancel exception, like the retrieve's count
      return [&out, received] { out.what.set_value("cancelled " + std::to_string(received)); };
    } catch (const std::exception& e) {
      return [&out, m = std::string(e.what())] { out.what.set_value("failed: " + m); };
    }
  };
}

TEST(JobRunner, DeliversTheResultAfterTheJobCountsAsDone) {
  JobRunner runner;
  Outcome out;
  bool busyWhenDelivered = true;
  ASSERT_TRUE(runner.start(
      [&]() -> JobRunner::Deliver {
        return [&] {
          busyWhenDelivered = runner.busy();
          out.what.set_value("done");
        };
      },
      mapError(out)));
  EXPECT_EQ(out.get(), "done");
  EXPECT_FALSE(busyWhenDelivered);
  // The next job may start from the delivery on: the finished thread is reaped first.
  Outcome second;
  ASSERT_TRUE(runner.start([&]() -> JobRunner::Deliver { return [&] { second.what.set_value("again"); }; },
                           mapError(second)));
  EXPECT_EQ(second.get(), "again");
}

TEST(JobRunner, OneJobAtATimeAndCancelReachesIt) {
  JobRunner runner;
  Outcome out;
  std::atomic<bool> running{false};
  ASSERT_TRUE(runner.start(
      [&]() -> JobRunner::Deliver {
        running = true;
        int polls = 0;
        while (!runner.cancelRequested()) {
          ++polls;
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        throw polls > 0 ? 7 : 0;
      },
      mapError(out)));
  while (!running) std::this_thread::yield();
  EXPECT_TRUE(runner.busy());
  Outcome refused;
  EXPECT_FALSE(runner.start([]() -> JobRunner::Deliver { return [] {}; }, mapError(refused)));
  runner.cancel();
  EXPECT_EQ(out.get(), "cancelled 7");
}

TEST(JobRunner, EachExceptionGoesThroughTheOwnersHandler) {
  JobRunner runner;
  Outcome out;
  ASSERT_TRUE(runner.start([]() -> JobRunner::Deliver { throw std::runtime_error("the server has no series 1.2"); },
                           mapError(out)));
  EXPECT_EQ(out.get(), "failed: the server has no series 1.2");
}

TEST(JobRunner, DestructorCancelsAndWaits) {
  auto ended = std::make_shared<std::atomic<bool>>(false);
  {
    JobRunner runner;
    ASSERT_TRUE(runner.start(
        [&runner, ended]() -> JobRunner::Deliver {
          while (!runner.cancelRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
          return [ended] { *ended = true; };
        },
        [](std::exception_ptr) -> JobRunner::Deliver { return [] {}; }));
  }
  EXPECT_TRUE(*ended);
}

}  // namespace
