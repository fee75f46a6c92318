#pragma once
// Runs independent work items on a fixed number of worker threads.
//
// task(i) is called exactly once for each i in [0, count), from one of `jobs`
// std::threads (jobs is clamped to [1, count]); items are handed out in
// increasing order. The caller's thread only waits and redraws `progress`.
// If tasks throw, the remaining items are skipped and the exception of the
// lowest item that threw is rethrown once all threads have stopped.
// Results must not depend on `jobs`: write item i's result to slot i.

#include <cstddef>
#include <functional>

#include "cartpole/analysis/progress.h"

namespace cartpole::analysis {

void run_parallel(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& task,
                  ProgressLine& progress);

}  // namespace cartpole::analysis
