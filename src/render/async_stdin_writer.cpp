#include "async_stdin_writer.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace cartpole {

AsyncStdinWriter::AsyncStdinWriter(Subprocess& child, std::size_t depth, const std::atomic<bool>* stop)
    : child_(child), depth_(std::max<std::size_t>(1, depth)), stop_(stop), thread_([this] { work(); }) {}

AsyncStdinWriter::~AsyncStdinWriter() {
  {
    std::lock_guard lock(mutex_);
    queue_.clear();
  }
  join();
}

void AsyncStdinWriter::join() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool AsyncStdinWriter::push(std::size_t size, const std::function<void(std::uint8_t*)>& fill) {
  std::unique_lock lock(mutex_);
  const auto ready = [&] { return queue_.size() + (in_flight_ ? 1 : 0) < depth_ || failed_; };
  // A signal handler sets `stop` without notifying: look at it every 10 ms.
  while (!ready()) {
    if (stop_ != nullptr && stop_->load()) return false;
    changed_.wait_for(lock, std::chrono::milliseconds(10));
  }
  if (failed_ || stopping_) return false;
  std::vector<std::uint8_t> buffer;
  if (!spare_.empty()) {
    buffer = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  buffer.resize(size);
  fill(buffer.data());  // outside the lock
  lock.lock();
  queue_.push_back(std::move(buffer));
  lock.unlock();
  changed_.notify_all();
  return true;
}

bool AsyncStdinWriter::drain() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return (queue_.empty() && !in_flight_) || failed_; });
  }
  join();
  std::lock_guard lock(mutex_);
  return !failed_;
}

void AsyncStdinWriter::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping, nothing left to write
    std::vector<std::uint8_t> buffer = std::move(queue_.front());
    queue_.pop_front();
    in_flight_ = true;
    lock.unlock();
    const bool ok = child_.write_stdin(buffer.data(), buffer.size());
    lock.lock();
    in_flight_ = false;
    failed_ = !ok;
    if (ok && spare_.size() < depth_) spare_.push_back(std::move(buffer));
    changed_.notify_all();
    if (failed_) return;
  }
}

}  // namespace cartpole
