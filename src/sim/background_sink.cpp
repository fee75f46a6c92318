#include "cartpole/sim/background_sink.h"

#include <utility>

namespace cartpole {

BackgroundSink::BackgroundSink(TrajectorySink& inner) : inner_(inner), thread_([this] { work(); }) {}

BackgroundSink::~BackgroundSink() { stop(); }

void BackgroundSink::rethrow_error() {
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void BackgroundSink::write(const Trajectory& block, std::size_t count) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !has_waiting_ || error_; });
  rethrow_error();
  waiting_ = block;  // copy-assignment: each column keeps its capacity
  waiting_count_ = count;
  has_waiting_ = true;
  changed_.notify_all();
}

void BackgroundSink::finish() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return (!has_waiting_ && !busy_) || error_; });
  }
  stop();
  rethrow_error();  // the worker has stopped: nothing else touches error_
}

void BackgroundSink::stop() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void BackgroundSink::work() {
  Trajectory working;  // swapped with waiting_: the two buffers trade places
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return has_waiting_ || stopping_; });
    if (stopping_) return;  // finish() saw nothing waiting; the destructor drops it
    std::swap(working, waiting_);
    const std::size_t count = waiting_count_;
    has_waiting_ = false;
    busy_ = true;
    changed_.notify_all();
    lock.unlock();
    std::exception_ptr error;
    try {
      inner_.write(working, count);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    error_ = error;
    changed_.notify_all();
    if (error_) return;  // no row after a failed block
  }
}

}  // namespace cartpole
