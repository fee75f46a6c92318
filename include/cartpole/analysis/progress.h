#pragma once
// Progress of a long command on stderr:
//   "sweep: 120/400 rollouts  55.2 rollouts/s  5 s left"
// On a terminal the line is redrawn in place, at most every 0.2 s, and
// finish() ends it with a newline. Elsewhere (a log file, a pipe, a batch
// job) it is a whole line at most every 10 s, so a log gets a few lines,
// not thousands of carriage returns; a command shorter than that prints
// nothing, and finish() adds a last line only after an earlier one.

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>

namespace cartpole::analysis {

enum class ProgressMode { kOff, kTerminal, kLog };

class ProgressLine {
 public:
  // `label` starts the line; `total` is the number of work items. The mode
  // follows stderr: kTerminal on a terminal, else kLog.
  ProgressLine(std::string label, std::size_t total);
  // enabled: kTerminal; not: kOff.
  ProgressLine(std::string label, std::size_t total, bool enabled);
  // Explicit mode, stream and kLog interval (tests).
  ProgressLine(std::string label, std::size_t total, ProgressMode mode, std::FILE* out,
               std::chrono::milliseconds log_interval = std::chrono::seconds(10));
  [[nodiscard]] bool enabled() const { return mode_ != ProgressMode::kOff; }
  [[nodiscard]] ProgressMode mode() const { return mode_; }
  // What the items are called on the line ("rollouts" unless set, "frames").
  void count_as(std::string unit) { unit_ = std::move(unit); }
  // `done` items finished so far.
  void update(std::size_t done);
  void finish(std::size_t done);

 private:
  void draw(std::size_t done);
  std::string label_;
  std::string unit_ = "rollouts";
  std::size_t total_;
  ProgressMode mode_;
  std::FILE* out_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::size_t lines_ = 0;  // kLog lines written
};

}  // namespace cartpole::analysis
