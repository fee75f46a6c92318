#include "cartpole/analysis/parallel.h"

#include "cartpole/base/parallel.h"

namespace cartpole::analysis {

void run_parallel(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& task,
                  ProgressLine& progress) {
  cartpole::run_parallel(count, jobs, task, [&progress](std::size_t done, bool last) {
    if (last) {
      progress.finish(done);
    } else {
      progress.update(done);
    }
  });
}

}  // namespace cartpole::analysis
