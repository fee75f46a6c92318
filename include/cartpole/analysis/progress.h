#pragma once
// A one-line progress report on stderr, redrawn in place:
//   "sweep: 120/400 rollouts  55.2 rollouts/s  5 s left"
// It draws only when enabled (the default: when stderr is a terminal), at
// most every 0.2 s, and ends with a newline in finish().

#include <chrono>
#include <cstddef>
#include <string>

namespace cartpole::analysis {

class ProgressLine {
 public:
  // `label` starts the line; `total` is the number of work items.
  ProgressLine(std::string label, std::size_t total);
  ProgressLine(std::string label, std::size_t total, bool enabled);
  [[nodiscard]] bool enabled() const { return enabled_; }
  // `done` items finished so far.
  void update(std::size_t done);
  void finish(std::size_t done);

 private:
  void draw(std::size_t done);
  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace cartpole::analysis
