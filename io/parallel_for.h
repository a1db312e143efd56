// Runs independent work items on all cores; progress and cancellation stay on the caller's thread.
#pragma once
#include <cstddef>
#include <functional>

#include "io/series.h"

namespace io::detail {

// Calls task(i) for every i in [0, count) from hardware_concurrency() threads (the calling
// thread is one of them). After each item the calling thread reports
// progress(from + (to - from) * done / count); when that returns false the remaining items
// are dropped and io::Cancelled is thrown. The first exception a task throws is rethrown.
// How many threads parallelFor uses for `count` items.
size_t threadsFor(size_t count);

void parallelFor(size_t count, const std::function<void(size_t)>& task, const Progress& progress, double from = 0,
                 double to = 1);

}  // namespace io::detail
