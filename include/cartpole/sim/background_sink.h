#pragma once
// BackgroundSink: hands a streaming rollout's row blocks to another sink on
// a thread of its own, so that formatting and writing them (a CSV file:
// ~0.9 us a row, more than the loop's own period) overlaps the loop instead
// of pausing it. In: blocks from run_rollout, in order; out: the same rows,
// in the same order, given to `inner` on the worker thread.
//
// write() copies the block into a buffer reused from block to block (no
// allocation once the first two blocks have been seen) and returns; it
// waits only while the previous block is still waiting for the worker. An
// exception thrown by `inner` (a full disk, say) is rethrown by the next
// write() or by finish(). `inner` must not be used by anyone else until
// finish() has returned.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>

#include "cartpole/sim/trajectory.h"

namespace cartpole {

class BackgroundSink final : public TrajectorySink {
 public:
  // `inner` must outlive this object.
  explicit BackgroundSink(TrajectorySink& inner);
  // Stops the worker; a block not yet given to `inner` is dropped (the
  // caller is giving up on the output, e.g. after an exception).
  ~BackgroundSink() override;
  BackgroundSink(const BackgroundSink&) = delete;
  BackgroundSink& operator=(const BackgroundSink&) = delete;

  void write(const Trajectory& block, std::size_t count) override;
  // Waits until `inner` has every row, then stops the worker. Rethrows
  // what `inner` threw, if it did.
  void finish();

 private:
  void work();
  void stop();
  void rethrow_error();  // with mutex_ held, or once the worker has stopped

  TrajectorySink& inner_;
  std::mutex mutex_;
  std::condition_variable changed_;
  Trajectory waiting_;    // the next block for the worker, when has_waiting_
  std::size_t waiting_count_ = 0;
  bool has_waiting_ = false;
  bool busy_ = false;     // the worker is inside inner_.write()
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;    // last: started after every member it uses
};

}  // namespace cartpole
