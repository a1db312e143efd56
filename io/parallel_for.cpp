#include "io/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace io::detail {

size_t threadsFor(size_t count) { return std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), count); }

void parallelFor(size_t count, const std::function<void(size_t)>& task, const Progress& progress, double from,
                 double to) {
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto work = [&](bool reports) {
    for (size_t i; !stop && (i = next++) < count;) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
      const size_t finished = ++done;
      if (reports && progress && !stop && !progress(from + (to - from) * double(finished) / double(count))) stop = true;
    }
  };
  const size_t threads = threadsFor(count);
  std::vector<std::thread> helpers;
  for (size_t t = 1; t < threads; ++t) helpers.emplace_back(work, false);
  work(true);
  for (auto& h : helpers) h.join();
  if (failure) std::rethrow_exception(failure);
  if (stop) throw Cancelled();
  if (progress && !progress(to)) throw Cancelled();
}

}  // namespace io::detail
