#pragma once
// base/parallel.h's worker pool with a progress line: `progress` is
// redrawn while the items run and finished once they have.

#include <cstddef>
#include <functional>

#include "cartpole/analysis/progress.h"

namespace cartpole::analysis {

void run_parallel(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& task,
                  ProgressLine& progress);

}  // namespace cartpole::analysis
