#pragma once
// AsyncStdinWriter: feeds a child's stdin from a thread of its own, so the
// caller can render the next frame while the child (ffmpeg) takes the
// previous one. In: byte buffers, filled by the caller, in order; out: the
// same bytes, in order, on the child's stdin. At most `depth` buffers are queued or being
// written; push() blocks beyond.
//
// A write that fails (the child closed its stdin) stops the thread; push()
// and drain() then return false, and the caller reads the child's log.
// With a stop token, a push() that waits for room gives up (false) once
// the token is set, so a stop never waits for the child to catch up.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "cartpole/render/subprocess.h"

namespace cartpole {

class AsyncStdinWriter {
 public:
  // `child` must outlive this object; so must `stop` (may be null).
  AsyncStdinWriter(Subprocess& child, std::size_t depth, const std::atomic<bool>* stop = nullptr);
  // Stops the thread; buffers still waiting are dropped (one being
  // written is finished).
  ~AsyncStdinWriter();
  AsyncStdinWriter(const AsyncStdinWriter&) = delete;
  AsyncStdinWriter& operator=(const AsyncStdinWriter&) = delete;

  // Queues `size` bytes that `fill` writes into the buffer it is given
  // (a reused one, so no allocation per frame). False if an earlier write
  // failed, or if `stop` was set while it waited for room.
  [[nodiscard]] bool push(std::size_t size, const std::function<void(std::uint8_t*)>& fill);
  // Waits until everything queued is written and stops the thread. False
  // if a write failed.
  [[nodiscard]] bool drain();

 private:
  void work();
  void join();

  Subprocess& child_;
  std::size_t depth_;
  const std::atomic<bool>* stop_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<std::uint8_t>> queue_;  // waiting to be written
  std::vector<std::vector<std::uint8_t>> spare_;  // written buffers, reused by push()
  bool in_flight_ = false;  // the thread is writing a buffer taken from queue_
  bool failed_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace cartpole
