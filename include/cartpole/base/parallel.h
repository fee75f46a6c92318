#pragma once
// Runs independent work items on a fixed number of worker threads.
//
// task(i) is called exactly once for each i in [0, count), from one of `jobs`
// std::threads (jobs is clamped to [1, count]); items are handed out in
// increasing order. The caller's thread only waits and calls
// progress(done, false) about every 0.1 s with the number of items finished,
// then progress(done, true) once when all threads have stopped (count 0:
// returns at once, no call).
// If tasks throw, the remaining items are skipped and the exception of the
// lowest item that threw is rethrown after that last progress call.
// Results must not depend on `jobs`: write item i's result to slot i.

#include <cstddef>
#include <functional>

namespace cartpole {

void run_parallel(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& task,
                  const std::function<void(std::size_t done, bool last)>& progress);

}  // namespace cartpole
